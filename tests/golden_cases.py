"""Golden case trees: every cases/*.toml rendered for both methods, saved under
tests/golden/<case>/<method>/ and compared file by file in tests/test_golden.py, so that
every template change shows up as a reviewed diff.

After a deliberate template change, rewrite them and review the diff:
    .venv/bin/python tests/golden_cases.py
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
GOLDEN = REPO / "tests" / "golden"
sys.path.insert(0, str(REPO))

from harness.case.case import CASES_DIR, load_case  # noqa: E402
from harness.case.methods import KEYS  # noqa: E402
from harness.case.render import render_case  # noqa: E402
from harness.toolchain import Toolchain  # noqa: E402

#: A fixed toolchain, so the saved Allrun does not depend on where the repository is.
TOOLCHAIN = Toolchain(
    project_dir=Path("/usr/share/openfoam"), build_dir=Path("/opt/proppant-harness/build")
)


def case_names() -> list[str]:
    return sorted(p.stem for p in CASES_DIR.glob("*.toml"))


def render(name: str, method: str, dest: Path) -> Path:
    return render_case(load_case(name), method, dest, TOOLCHAIN)


def files(root: Path) -> dict[str, Path]:
    return {p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*")) if p.is_file()}


def main() -> int:
    if GOLDEN.exists():
        shutil.rmtree(GOLDEN)
    for name in case_names():
        for method in KEYS:
            render(name, method, GOLDEN / name / method)
    print(f"rewrote {GOLDEN}; review with `git diff --stat tests/golden`")
    return 0


if __name__ == "__main__":
    sys.exit(main())
