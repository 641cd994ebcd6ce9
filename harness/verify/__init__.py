"""One module per verification check: a small case, a measurement, the expected value.

Every check renders and runs through the same pipeline as `harness run` (render ->
Allrun -> fields) and returns a CheckResult whose JSON has measured, expected, rel_error,
tolerance and passed.
"""

from .core import CheckResult  # noqa: F401

CHECKS = ("hele-shaw", "settling", "gravity-current", "mass", "rest", "advection")
