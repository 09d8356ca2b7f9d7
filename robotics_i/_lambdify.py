"""One numeric function per symbolic expression.

``lambdify`` turns a sympy matrix into a numpy function, but entries that do
not depend on the arguments come back as Python scalars, so a plain
``np.array`` of the result is ragged for batched input.  :func:`vectorize`
broadcasts every entry to the batch shape and puts the batch axes first, the
layout used everywhere in the package: ``(..., rows, cols)`` for a matrix and
``(..., rows)`` for a column vector.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import sympy as sp
from numpy.typing import NDArray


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
    if isinstance(expr, sp.MatrixBase):
        shape = expr.shape
        entries = list(expr)
        column = shape[1] == 1
    else:
        shape = ()
        entries = [sp.sympify(expr)]
        column = False
    raw = sp.lambdify(list(args), entries, modules="numpy", cse=True)

    def f(*values: object) -> NDArray[np.float64]:
        arrays = [np.asarray(v, dtype=float) for v in values]
        batch = np.broadcast_shapes(*(a.shape for a in arrays)) if arrays else ()
        out = np.empty((*batch, len(entries)))
        for k, e in enumerate(raw(*arrays)):
            out[..., k] = e
        if shape == ():
            return out[..., 0]
        if column:
            return out
        return out.reshape(*batch, *shape)

    return f
