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


def _build_is_current(tc: Toolchain) -> bool:
    """The build script's own test: the content hash of solvers/ and the registry."""
    script = REPO_ROOT / "scripts" / "build-solvers.sh"
    done = subprocess.run(
        ["bash", str(script), "--check", str(tc.build_dir)], capture_output=True, text=True
    )
    return done.returncode == 0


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

    # The build script keeps a content hash of what it built (wmake does not relink an
    # application when only the library changed, so the binaries' own times say nothing).
    stale = not _build_is_current(tc)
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
