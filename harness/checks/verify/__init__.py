"""One module per verification check: a small case, a measurement, the expected value.

Every check renders and runs through the same pipeline as `harness run` (render ->
Allrun -> fields) and returns a CheckResult whose JSON has measured, expected, rel_error,
tolerance and passed.
"""

from importlib import import_module
from types import ModuleType

from .core import CheckResult  # noqa: F401

#: check name -> its module; each module has run(method, workdir, **options) -> CheckResult.
_MODULES = {
    "hele-shaw": "hele_shaw",
    "settling": "settling",
    "sedimentation": "sedimentation",
    "gravity-current": "gravity_current",
    "mass": "mass",
    "rest": "rest",
    "advection": "advection",
}
CHECKS = tuple(_MODULES)


def check_module(name: str) -> ModuleType:
    return import_module(f".{_MODULES[name]}", __name__)
