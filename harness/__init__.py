"""proppant-harness: concentration transport vs MP-PIC for proppant in a fracture slot.

The Python API (harness/api.py): ``from harness import Case, simulate, load``. The names load on
first use, so that the command line starts without pandas and matplotlib.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"
__all__ = ["Case", "Run", "load", "simulate"]

if TYPE_CHECKING:
    from .api import Case, Run, load, simulate


def __getattr__(name: str) -> Any:
    if name in __all__:
        from . import api

        return getattr(api, name)
    raise AttributeError(f"module 'harness' has no attribute {name!r}")
