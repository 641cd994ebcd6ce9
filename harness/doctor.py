"""`harness doctor`: what is installed, what is built, what is missing."""

from __future__ import annotations

import importlib.metadata
import subprocess
from dataclasses import dataclass

from .toolchain import OUR_APPS, OUR_LIBS, REPO_ROOT, Toolchain

#: The runtime dependencies of pyproject.toml (the distributions, as pip names them).
PYTHON_DEPENDENCIES = (
    "numpy",
    "jinja2",
    "meshio",
    "pyvista",
    "pandas",
    "foamlib",
    "matplotlib",
    "rich",
)


@dataclass
class Check:
    name: str
    ok: bool
    detail: str


def _newest_source_mtime() -> float:
    newest = 0.0
    for p in (REPO_ROOT / "solvers").rglob("*"):
        if (
            p.is_file()
            and "lnInclude" not in p.parts
            and not any(part.startswith("linux64") for part in p.parts)
        ):
            newest = max(newest, p.stat().st_mtime)
    return newest


def checks() -> list[Check]:
    tc = Toolchain.locate()
    result: list[Check] = []
    etc_ok = (tc.etc_dir / "controlDict").is_file()
    result.append(
        Check(
            "OpenFOAM package",
            etc_ok and tc.version() != "unknown",
            f"openfoam {tc.version()}, etc {tc.etc_dir}",
        )
    )
    try:
        out = tc.run(["blockMesh", "-help"], timeout=30)
        ok = out.returncode == 0
        detail = "blockMesh runs" if ok else (out.stderr.strip().splitlines() or ["failed"])[-1]
    except (OSError, subprocess.TimeoutExpired) as exc:
        ok, detail = False, f"blockMesh: {exc}"
    result.append(Check("OpenFOAM environment", ok, detail))

    stamp = tc.source_tree / ".harness-prepared"
    result.append(
        Check(
            "OpenFOAM source tree",
            stamp.is_file(),
            f"{tc.source_tree} ({stamp.read_text().strip()})"
            if stamp.is_file()
            else f"{tc.source_tree} not prepared",
        )
    )

    # scripts/build-solvers.sh writes this stamp after each successful build (wmake does
    # not relink an application when only the library changed, so binaries' own times
    # say nothing).
    stamp = tc.build_dir / "platforms" / ".solvers-hash"
    stale = not stamp.is_file() or stamp.stat().st_mtime < _newest_source_mtime()
    for name in OUR_APPS:
        path = tc.bin_dir / name
        if not path.is_file():
            result.append(Check(f"solver {name}", False, f"{path} not built"))
        else:
            result.append(
                Check(
                    f"solver {name}",
                    not stale,
                    "stale: solvers/ changed since the build" if stale else str(path),
                )
            )
    for name in OUR_LIBS:
        path = tc.lib_dir / name
        result.append(
            Check(
                f"library {name}",
                path.is_file(),
                str(path) if path.is_file() else f"{path} not built",
            )
        )

    for dist in PYTHON_DEPENDENCIES:
        try:
            result.append(Check(f"python {dist}", True, importlib.metadata.version(dist)))
        except importlib.metadata.PackageNotFoundError:
            result.append(Check(f"python {dist}", False, "not installed"))

    return result


def main() -> int:
    results = checks()
    width = max(len(c.name) for c in results)
    for c in results:
        print(f"{'ok ' if c.ok else 'MISSING'.ljust(3)} {c.name.ljust(width)}  {c.detail}")
    missing = [c for c in results if not c.ok]
    if missing:
        print(f"\n{len(missing)} problem(s); `make setup` installs and builds everything.")
        return 1
    print("\nall good")
    return 0
