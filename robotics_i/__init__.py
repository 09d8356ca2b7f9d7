"""robotics_i: verified solvers for the Robotics I written exam of 9 January 2015.

Modules by concept: :mod:`~robotics_i.kinematics`, :mod:`~robotics_i.uncertainty`,
:mod:`~robotics_i.workspace`, :mod:`~robotics_i.timing`, :mod:`~robotics_i.control`; the exercises
composed in :mod:`~robotics_i.exercises`, the exam's data and stated values in :mod:`~robotics_i.exam`,
their comparison in :mod:`~robotics_i.check`.

The three solvers are also reachable from the package itself; submodules are imported on first use,
so ``import robotics_i`` costs nothing beyond Python.

Examples
--------
>>> import robotics_i
>>> round(robotics_i.solve_ex1().uncertainty.max_norm * 1e3, 4)
0.5054
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

_LAZY = {"solve_ex1": "exercises", "solve_ex2": "exercises", "solve_ex3": "exercises", "check_all": "check"}
__all__ = ["__version__", *_LAZY]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
