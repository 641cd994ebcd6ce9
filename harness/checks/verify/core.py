"""What every verification check shares: the result type and render + run."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ...case.case import REPO_ROOT, Case, paper_case
from ...errors import HarnessError
from ...run.pipeline import prepare_case, run_one
from ...toolchain import Toolchain


@dataclass
class CheckResult:
    check: str
    method: str
    measured: float
    expected: float
    tolerance: float
    unit: str
    rel_error: float = math.nan
    passed: bool = False
    case_dir: str = ""
    details: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def relative(
        cls,
        check: str,
        method: str,
        measured: float,
        expected: float,
        tolerance: float,
        unit: str,
        **kw: Any,
    ) -> CheckResult:
        rel = abs(measured - expected) / abs(expected) if expected else math.inf
        return cls(check, method, measured, expected, tolerance, unit, rel, rel <= tolerance, **kw)

    def to_json(self) -> dict[str, Any]:
        return {
            "check": self.check,
            "method": self.method,
            "measured": self.measured,
            "expected": self.expected,
            "rel_error": self.rel_error,
            "tolerance": self.tolerance,
            "passed": bool(self.passed),
            "unit": self.unit,
            "case_dir": self.case_dir,
            **self.details,
        }

    def summary(self) -> str:
        mark = "PASS" if self.passed else "FAIL"
        return (
            f"{mark} {self.check} ({self.method}): measured {self.measured:.6g} {self.unit}, "
            f"expected {self.expected:.6g} {self.unit}, rel. error {self.rel_error:.3g} "
            f"(tolerance {self.tolerance:g})"
        )


def base_case(name: str) -> Case:
    """Verification cases start from the paper's Table 1 parameters."""
    case = paper_case(1000)
    case.name = name
    case.description = f"verification case {name}"
    return case


def default_workdir(check: str, method: str) -> Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    return REPO_ROOT / "reports" / "verify" / f"{check}-{method}-{stamp}"


def run_check_case(case: Case, method: str, workdir: Path, watchdog: float = 300.0) -> Path:
    """Render the case into workdir/<method> and run it; a solver fault raises."""
    case_dir = Path(workdir) / method
    toolchain = Toolchain.locate()
    prepare_case(case, method, case_dir, toolchain)
    result = run_one(case_dir, toolchain, watchdog)
    if not result.ok:
        raise HarnessError(result.message + "\n" + "\n".join(result.log_tail))
    return case_dir
