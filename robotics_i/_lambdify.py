"""One numeric function per symbolic expression.

Every formula of the package is a sympy expression built once by a *builder* registered with
:func:`formula` under a name (``"anthropomorphic_3r.J"``).  ``lambdify(..., cse=True)`` turns it into
Python source; :mod:`robotics_i._codegen` writes that source for every registered formula into
``robotics_i/_generated.py``, so that solving an exercise needs neither sympy's derivations nor its
compiler at run time (a test regenerates the module and requires it to be identical).  :func:`compiled`
returns the numeric function of a name: from the generated module, or, for a formula it does not hold,
built from sympy on first use (correct, only slower).

Three kinds of numeric function exist:

* ``"batch"``: numpy, broadcast over any batch of inputs, with the batch axes first, the layout used
  everywhere in the package: ``(..., rows, cols)`` for a matrix, ``(..., rows)`` for a column vector
  and ``(...)`` for a scalar;
* ``"point"``: the ``math`` module on Python floats, returning the flat list of entries (for inner
  loops such as the right-hand side of an ODE);
* ``"mpmath"``: the ``mpmath`` module on one point, returning the flat list of entries, evaluated at the
  working precision of the caller (for the few values that must not lose digits to cancellation).

:func:`vectorize` compiles an expression that is not registered (a model a user builds) in the batch
layout.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    import sympy as sp

__all__ = ["FORMULAS", "compiled", "formula", "function_source", "point_mpmath", "vectorize"]

Kind = Literal["batch", "point", "mpmath"]
Builder = Callable[[], tuple[Any, Sequence[Any]]]

#: name -> (builder returning ``(expression, arguments)``, kind)
FORMULAS: dict[str, tuple[Builder, Kind]] = {}


def formula(name: str, kind: Kind = "batch") -> Callable[[Builder], Builder]:
    """Register ``builder`` (no arguments, returns ``(expression, arguments)``) as the formula ``name``."""

    def register(builder: Builder) -> Builder:
        FORMULAS[name] = (builder, kind)
        return builder

    return register


def _shape(expr: Any) -> tuple[int, ...]:
    import sympy as sp

    if isinstance(expr, sp.MatrixBase):
        return tuple(expr.shape)
    if isinstance(expr, list | tuple):
        return (len(expr),)
    return ()


def _entries(expr: Any) -> list[Any]:
    import sympy as sp

    if isinstance(expr, sp.MatrixBase):
        return list(expr)
    if isinstance(expr, list | tuple):
        return list(expr)
    return [sp.sympify(expr)]


def _lambdify(args: Sequence[Any], entries: list[Any], kind: Kind) -> Callable[..., list[Any]]:
    import mpmath
    import sympy as sp
    from sympy.printing.numpy import NumPyPrinter
    from sympy.printing.pycode import MpmathPrinter, PythonCodePrinter

    printers = {"batch": NumPyPrinter, "point": PythonCodePrinter, "mpmath": MpmathPrinter}
    printer = printers[kind]({"fully_qualified_modules": True})
    modules = {"batch": [{"numpy": np}, "numpy"], "point": [{"math": math}, "math"],
               "mpmath": [{"mpmath": mpmath}, "mpmath"]}[kind]  # fmt: skip
    return sp.lambdify(list(args), entries, modules=modules, cse=True, printer=printer, dummify=False)


def function_source(name: str) -> tuple[str, tuple[int, ...]]:
    """Python source of the numeric function of formula ``name`` (``def f(...)``) and its shape."""
    import inspect

    builder, kind = FORMULAS[name]
    expr, args = builder()
    fn = _lambdify(args, _entries(expr), kind)
    src = inspect.getsource(fn).replace("def _lambdifygenerated(", f"def {python_name(name)}(", 1)
    return src, _shape(expr)


def python_name(name: str) -> str:
    """The identifier of formula ``name`` in the generated module."""
    return "f_" + name.replace(".", "__")


def _batched(raw: Callable[..., list[Any]], shape: tuple[int, ...]) -> Callable[..., NDArray[np.float64]]:
    size = math.prod(shape) if shape else 1
    column = len(shape) == 2 and shape[1] == 1

    def f(*values: object) -> NDArray[np.float64]:
        arrays = [np.asarray(v, dtype=float) for v in values]
        batch = np.broadcast_shapes(*(a.shape for a in arrays)) if arrays else ()
        out = np.empty((*batch, size))
        for k, e in enumerate(raw(*arrays)):
            out[..., k] = e
        if not shape:
            return out[..., 0]
        if column or len(shape) == 1:
            return out
        return out.reshape(*batch, *shape)

    return f


@functools.cache
def compiled(name: str) -> Callable[..., Any]:
    """The numeric function of the registered formula ``name`` (see the module docstring).

    Examples
    --------
    >>> from robotics_i import kinematics
    >>> f = compiled("planar_2r.p")
    >>> f(0.0, 0.0, 1.0, 2.0).tolist()
    [3.0, 0.0]
    """
    raw: Callable[..., list[Any]] | None = None
    try:
        from . import _generated

        if name in _generated.FUNCTIONS:
            raw, shape, kind = _generated.FUNCTIONS[name], _generated.SHAPES[name], _generated.KINDS[name]
    except ImportError:  # pragma: no cover - the module is part of the package
        pass
    if raw is None:
        if name not in FORMULAS:
            raise KeyError(f"no formula named {name!r}")
        builder, kind = FORMULAS[name]
        expr, args = builder()
        raw, shape = _lambdify(args, _entries(expr), kind), _shape(expr)
    return raw if kind in ("point", "mpmath") else _batched(raw, shape)


def vectorize(expr: sp.Matrix | sp.Expr, args: Sequence[sp.Symbol]) -> Callable[..., NDArray[np.float64]]:
    """Compile ``expr`` into a batched numpy function of ``args``.

    Parameters
    ----------
    expr : sympy.Matrix or sympy.Expr
        The expression. A column vector gives results of shape ``(..., m)``,
        a matrix ``(..., m, n)`` and a scalar ``(...)``.
    args : sequence of sympy.Symbol
        Positional arguments of the numeric function, each an array; the
        arrays are broadcast against each other.

    Returns
    -------
    callable
        ``f(*values) -> ndarray``.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> f = vectorize(sp.Matrix([x**2, 1]), [x])
    >>> f(np.array([1.0, 2.0])).tolist()
    [[1.0, 1.0], [4.0, 1.0]]
    """
    return _batched(_lambdify(args, _entries(expr), "batch"), _shape(expr))


def point_mpmath(expr: sp.Matrix | sp.Expr, args: Sequence[sp.Symbol]) -> Callable[..., list[Any]]:
    """Compile ``expr`` into a function of one point on mpmath numbers, returning the flat list of entries.

    Examples
    --------
    >>> import mpmath
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> with mpmath.workdps(40):  # cos(x) - 1 keeps 20 of the 40 digits, where a double keeps none
    ...     print(mpmath.nstr(point_mpmath(sp.Matrix([sp.cos(x) - 1]), [x])(mpmath.mpf("1e-10"))[0], 15))
    -5.0e-21
    """
    return _lambdify(args, _entries(expr), "mpmath")
