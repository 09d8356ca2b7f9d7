"""Timing laws along a path.

* :class:`TrapezoidalProfile` -- rest-to-rest bang-coast-bang speed profile
  (triangular when the path is too short to reach ``v_max``), from one sympy
  ``Piecewise``.
* :func:`min_time_velocity_limited` -- the minimum-time traversal of a joint
  path ``q(s)`` under joint velocity limits ``|qdot_i| <= V_i`` only, with
  velocities allowed to switch instantly.  Since ``qdot_i = q_i'(s) sdot``, the
  fastest admissible speed at ``s`` is ``sdot_max(s) = min_i V_i / |q_i'(s)|``
  and, with no acceleration limit, travelling at it everywhere is optimal:
  ``T = int_0^L ds / sdot_max(s) = int_0^L max_i |q_i'(s)| / V_i ds``.
* :func:`rp_saturated_closed_form` -- for the planar RP robot moving on a line
  with joint 1 at full speed, the closed forms ``q2(t)``, ``s(t)`` and their
  derivatives, solved by sympy.
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass, field

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from ._lambdify import vectorize

__all__ = [
    "JointPath",
    "MinTimeResult",
    "RPClosedForm",
    "TimedJointMotion",
    "TrapezoidalProfile",
    "min_time_velocity_limited",
    "rp_saturated_closed_form",
    "trapezoid_expressions",
]


# --------------------------------------------------------------------------- trapezoid


@functools.cache
def trapezoid_expressions() -> dict[str, sp.Expr]:
    """Symbolic trapezoidal (and triangular) rest-to-rest profile.

    Returns a dict with the symbols ``t, L, v_max, a_max``, the timing
    quantities of both cases (``T_trap``, ``Ts_trap``, ``T_tri``, ``Ts_tri``,
    ``v_tri``) and the profile ``s``, ``sdot``, ``sddot`` as ``Piecewise`` in
    ``t`` with the symbols ``v_peak``, ``T_s`` (blend time) and ``T``.

    Examples
    --------
    >>> e = trapezoid_expressions()
    >>> e["T_trap"]
    L/v_max + v_max/a_max
    """
    t = sp.Symbol("t", real=True)
    L, vm, am = sp.symbols("L v_max a_max", positive=True)
    vp, Ts, T = sp.symbols("v_peak T_s T", positive=True)
    s = sp.Piecewise(
        (0, t < 0),
        (am * t**2 / 2, t < Ts),
        (vp * (t - Ts / 2), t < T - Ts),
        (L - am * (T - t) ** 2 / 2, t < T),
        (L, True),
    )
    sdot = sp.Piecewise((0, t < 0), (am * t, t < Ts), (vp, t < T - Ts), (am * (T - t), t < T), (0, True))
    sddot = sp.Piecewise((0, t < 0), (am, t < Ts), (0, t < T - Ts), (-am, t < T), (0, True))
    return {
        "t": t, "L": L, "v_max": vm, "a_max": am, "v_peak": vp, "T_s": Ts, "T": T,
        "s": s, "sdot": sdot, "sddot": sddot,
        "T_trap": L / vm + vm / am, "Ts_trap": vm / am,
        "T_tri": 2 * sp.sqrt(L / am), "Ts_tri": sp.sqrt(L / am), "v_tri": sp.sqrt(L * am),
        "L_min_cruise": vm**2 / am,
    }  # fmt: skip


@functools.cache
def _timing_fns():  # type: ignore[no-untyped-def]
    e = trapezoid_expressions()
    args = (e["L"], e["v_max"], e["a_max"])
    keys = ("T_trap", "Ts_trap", "T_tri", "Ts_tri", "v_tri", "L_min_cruise")
    return {k: vectorize(e[k], args) for k in keys}


@functools.cache
def _trapezoid_fns():  # type: ignore[no-untyped-def]
    e = trapezoid_expressions()
    args = (e["t"], e["L"], e["a_max"], e["v_peak"], e["T_s"], e["T"])
    return tuple(vectorize(e[k], args) for k in ("s", "sdot", "sddot"))


@functools.cache
def _trapezoid_point_fn():  # type: ignore[no-untyped-def]
    e = trapezoid_expressions()
    args = (e["t"], e["L"], e["a_max"], e["v_peak"], e["T_s"], e["T"])
    return sp.lambdify(args, (e["s"], e["sdot"]), modules="math", cse=True)


@dataclass(frozen=True)
class TrapezoidalProfile:
    """Rest-to-rest speed profile on a path of length ``L``.

    Accelerates at ``a_max`` for the blend time ``T_s``, cruises at
    ``v_peak``, decelerates at ``a_max``.  When ``L <= v_max^2 / a_max`` there
    is no cruise: the profile is triangular with ``v_peak = sqrt(L a_max) <= v_max``.

    Parameters
    ----------
    L : float
        Path length (m), > 0.
    v_max, a_max : float
        Speed (m/s) and acceleration (m/s^2) bounds, > 0.

    Examples
    --------
    >>> prof = TrapezoidalProfile(np.sqrt(5.0), 0.5, 5.0)
    >>> prof.kind, round(prof.T, 4), prof.T_s
    ('trapezoidal', 4.5721, 0.1)
    """

    L: float
    v_max: float
    a_max: float
    kind: str = field(init=False)
    T: float = field(init=False)
    T_s: float = field(init=False)
    v_peak: float = field(init=False)

    def __post_init__(self) -> None:
        L = v.positive(self.L, "L")
        vm = v.positive(self.v_max, "v_max")
        am = v.positive(self.a_max, "a_max")
        cruise = L > _timing_fns()["L_min_cruise"](L, vm, am)
        case = ("T_trap", "Ts_trap") if cruise else ("T_tri", "Ts_tri")
        fns = _timing_fns()
        values = {
            "L": L, "v_max": vm, "a_max": am,
            "kind": "trapezoidal" if cruise else "triangular",
            "T": float(fns[case[0]](L, vm, am)),
            "T_s": float(fns[case[1]](L, vm, am)),
            "v_peak": vm if cruise else float(fns["v_tri"](L, vm, am)),
        }  # fmt: skip
        for name, val in values.items():
            object.__setattr__(self, name, val)

    def _eval(self, k: int, t: ArrayLike) -> NDArray[np.float64]:
        ta = v.samples(t, "t")
        return _trapezoid_fns()[k](ta, self.L, self.a_max, self.v_peak, self.T_s, self.T)

    def s_sdot_at(self, t: float) -> tuple[float, float]:
        """``(s(t), sdot(t))`` at one instant, without input checks (for inner loops)."""
        return _trapezoid_point_fn()(float(t), self.L, self.a_max, self.v_peak, self.T_s, self.T)

    def s(self, t: ArrayLike) -> NDArray[np.float64]:
        """Arc length ``s(t)`` (m); 0 before the start and ``L`` after the end."""
        return self._eval(0, t)

    def sdot(self, t: ArrayLike) -> NDArray[np.float64]:
        """Speed ``s'(t)`` (m/s)."""
        return self._eval(1, t)

    def sddot(self, t: ArrayLike) -> NDArray[np.float64]:
        """Acceleration ``s''(t)`` (m/s^2)."""
        return self._eval(2, t)


# --------------------------------------------------------------- velocity-limited timing


@dataclass(frozen=True)
class JointPath:
    """A joint path ``q(s)``, ``s`` in ``[0, L]``, given symbolically.

    Parameters
    ----------
    s : sympy.Symbol
        The path parameter (arc length of the Cartesian path, m).
    q : sympy.ImmutableMatrix
        Joint coordinates as functions of ``s``, a column.
    L : float
        Path length, > 0.

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> JointPath(s, sp.ImmutableMatrix([s, s**2]), 1.0).dq_ds
    Matrix([
    [  1],
    [2*s]])
    """

    s: sp.Symbol
    q: sp.ImmutableMatrix
    L: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "L", v.positive(self.L, "L"))
        object.__setattr__(self, "q", sp.ImmutableMatrix(self.q))

    @property
    def dq_ds(self) -> sp.ImmutableMatrix:
        """``q'(s)``."""
        return sp.ImmutableMatrix(self.q.diff(self.s))

    @functools.cached_property
    def _fns(self):  # type: ignore[no-untyped-def]
        return vectorize(self.q, [self.s]), vectorize(self.dq_ds, [self.s])

    def q_of(self, s: ArrayLike) -> NDArray[np.float64]:
        """``q(s)``, shape ``(..., n)``."""
        return self._fns[0](v.samples(s, "s"))

    def dq_of(self, s: ArrayLike) -> NDArray[np.float64]:
        """``q'(s)``, shape ``(..., n)``."""
        return self._fns[1](v.samples(s, "s"))


@dataclass(frozen=True)
class TimedJointMotion:
    """Samples of a timed motion along a path.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Time (s).
    s, sdot : ndarray, shape (N,)
        Path parameter (m) and its speed (m/s).
    q, qdot : ndarray, shape (N, n)
        Joint positions and velocities.
    """

    t: NDArray[np.float64]
    s: NDArray[np.float64]
    sdot: NDArray[np.float64]
    q: NDArray[np.float64]
    qdot: NDArray[np.float64]


@dataclass(frozen=True)
class MinTimeResult:
    """Minimum-time traversal of a joint path under joint velocity limits.

    Attributes
    ----------
    path : JointPath
    V : ndarray
        Velocity limits.
    T : float
        Minimum motion time (s).
    breaks : ndarray
        Path parameters where the saturated joint changes or a ``q_i'``
        vanishes, with 0 and ``L``.
    saturated : tuple of int
        For each interval between consecutive ``breaks``, the joint at its
        limit (0-based).
    saturated_fraction : ndarray
        Per joint, the fraction of the path length on which it is saturated.
    """

    path: JointPath
    V: NDArray[np.float64]
    T: float
    breaks: NDArray[np.float64]
    saturated: tuple[int, ...]
    saturated_fraction: NDArray[np.float64]
    _t_nodes: NDArray[np.float64]
    _s_nodes: NDArray[np.float64]

    def sdot_max(self, s: ArrayLike) -> NDArray[np.float64]:
        """``min_i V_i / |q_i'(s)|`` (m/s; inf where no joint moves)."""
        return _sdot_max(self.path, self.V, v.samples(s, "s"))

    def sdot_limits(self, s: ArrayLike) -> NDArray[np.float64]:
        """Per-joint speed bounds ``V_i / |q_i'(s)|``, shape ``(..., n)``."""
        with np.errstate(divide="ignore"):
            return 1.0 / _ratios(self.path, self.V, v.samples(s, "s"))

    def sample(self, t: ArrayLike) -> TimedJointMotion:
        """The optimal motion at times ``t`` (s) in ``[0, T]`` (rounding just outside is clipped)."""
        ta = v.samples(t, "t")
        if ta.ndim != 1:
            raise v.InvalidParameterError("t", f"must be a 1-D array of times, got shape {ta.shape}")
        if np.any(ta < -1e-12) or np.any(ta > self.T * (1 + 1e-12)):
            raise v.InvalidParameterError("t", f"must lie in [0, T] = [0, {self.T:.6g}] s")
        s = self._s_of_t(np.clip(ta, 0.0, self.T))
        sdot = self.sdot_max(s)
        q = self.path.q_of(s)
        qdot = self.path.dq_of(s) * sdot[:, None]
        return TimedJointMotion(ta, s, sdot, q, qdot)

    def _s_of_t(self, t: NDArray[np.float64]) -> NDArray[np.float64]:
        from scipy import interpolate  # scipy is imported on first use, not with the package

        spline = interpolate.CubicHermiteSpline(self._t_nodes, self._s_nodes, self.sdot_max(self._s_nodes))
        return np.clip(spline(t), 0.0, self.path.L)


def _ratios(path: JointPath, V: NDArray[np.float64], s: ArrayLike) -> NDArray[np.float64]:
    """``|q_i'(s)| / V_i``: the time per unit of path each joint needs at its limit, shape ``(..., n)``."""
    return np.abs(path.dq_of(s)) / V


def _sdot_max(path: JointPath, V: NDArray[np.float64], s: NDArray[np.float64]) -> NDArray[np.float64]:
    with np.errstate(divide="ignore"):
        return 1.0 / np.max(_ratios(path, V, s), axis=-1)


def min_time_velocity_limited(path: JointPath, V: ArrayLike, *, n_grid: int = 2001) -> MinTimeResult:
    """Minimum-time motion along ``path`` with ``|qdot_i| <= V_i`` (velocity limits only).

    The optimal speed is ``sdot_max(s)``; ``T`` is the integral of its
    inverse, computed by adaptive quadrature on each interval between the
    breaks (switches of the saturated joint, zeros of some ``q_i'``), which are
    bracketed on a grid of ``n_grid`` points and refined by Brent's method.

    Parameters
    ----------
    path : JointPath
    V : array_like, shape (n,)
        Velocity limits, each > 0 (rad/s or m/s).
    n_grid : int
        Grid used to bracket the breaks (>= 10).

    Returns
    -------
    MinTimeResult

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> res = min_time_velocity_limited(JointPath(s, sp.ImmutableMatrix([s, 2 * s]), 1.0), [1.0, 1.0])
    >>> round(res.T, 12), res.saturated
    (2.0, (1,))
    """
    from scipy import integrate

    if not isinstance(path, JointPath):
        raise v.InvalidParameterError("path", f"must be a JointPath, got {type(path).__name__}")
    n = path.q.shape[0]
    Va = v.vector(V, "V", n)
    if np.any(Va <= 0):
        raise v.InvalidParameterError("V", f"each velocity limit must be > 0, got {Va.tolist()}")
    n_grid = v.positive_int(n_grid, "n_grid")
    if n_grid < 10:
        raise v.InvalidParameterError("n_grid", f"must be >= 10, got {n_grid}")
    L = path.L

    def ratios(s: ArrayLike) -> NDArray[np.float64]:
        return _ratios(path, Va, s)

    def g(s: float) -> float:
        return float(np.max(ratios(s)))

    grid = np.linspace(0.0, L, n_grid)
    breaks = [0.0, L]
    # zeros of each q_i' (kinks of |q_i'|)
    dq = path.dq_of(grid)
    for i in range(n):
        breaks += _roots(lambda x, i=i: float(path.dq_of(x)[i]), grid, dq[:, i])
    # switches of the saturated joint
    r = ratios(grid)
    for i in range(n):
        for j in range(i + 1, n):
            diff = r[:, i] - r[:, j]
            breaks += _roots(lambda x, i=i, j=j: float(np.subtract(*ratios(x)[[i, j]])), grid, diff)
    b = np.unique(np.clip(breaks, 0.0, L))
    b = b[np.concatenate([[True], np.diff(b) > 1e-12 * L])]
    pieces = [integrate.quad(g, lo, hi, epsabs=1e-13, epsrel=1e-12, limit=200)[0] for lo, hi in itertools.pairwise(b)]
    T = float(np.sum(pieces))
    mids = 0.5 * (b[:-1] + b[1:])
    sat = tuple(int(k) for k in np.argmax(ratios(mids), axis=-1))
    frac = np.zeros(n)
    for k, (lo, hi) in zip(sat, itertools.pairwise(b), strict=True):
        frac[k] += (hi - lo) / L
    # time at dense nodes, for s(t): Gauss-Legendre on each sub-interval
    s_nodes = np.unique(np.concatenate([grid, b]))
    x, w = np.polynomial.legendre.leggauss(8)
    lo, hi = s_nodes[:-1], s_nodes[1:]
    pts = 0.5 * (hi - lo)[:, None] * (x + 1.0) + lo[:, None]
    dt = 0.5 * (hi - lo) * (np.max(ratios(pts), axis=-1) @ w)
    t_nodes = np.concatenate([[0.0], np.cumsum(dt)])
    t_nodes *= T / t_nodes[-1]  # quadrature total is the reference
    return MinTimeResult(path, Va, T, b, sat, frac, t_nodes, s_nodes)


def _roots(fun, grid: NDArray[np.float64], vals: NDArray[np.float64]) -> list[float]:  # type: ignore[no-untyped-def]
    """Roots of ``fun`` bracketed by sign changes of its samples ``vals`` on ``grid``."""
    from scipy import optimize

    out = [float(x) for x, y in zip(grid, vals, strict=True) if y == 0.0]
    idx = np.flatnonzero(vals[:-1] * vals[1:] < 0)
    out += [optimize.brentq(fun, grid[k], grid[k + 1], xtol=1e-15) for k in idx]
    return out


# ------------------------------------------------------------- RP closed-form solution


@dataclass(frozen=True)
class RPClosedForm:
    """Closed-form timing of the RP robot on a line with joint 1 at constant speed.

    With ``q1(t) = q1(0) + sigma V1 t`` (``sigma`` the sign of the motion),
    equating ``q2 (cos q1, sin q1)`` with ``A + u s`` gives a linear system
    in ``(q2, s)`` solved by sympy; its time derivatives follow.

    Attributes
    ----------
    t : sympy.Symbol
    q1, q2, s, q2dot, sdot : sympy.Expr
        Functions of ``t``.
    T : sympy.Expr
        ``|q1(B) - q1(A)| / V1``.
    """

    t: sp.Symbol
    q1: sp.Expr
    q2: sp.Expr
    s: sp.Expr
    q2dot: sp.Expr
    sdot: sp.Expr
    T: sp.Expr

    def evaluate(self, t: ArrayLike) -> dict[str, NDArray[np.float64]]:
        """Numeric ``q1, q2, s, q2dot, sdot`` at times ``t``."""
        ta = v.samples(t, "t")
        out = self._fn(np.atleast_1d(ta))
        return {k: out[..., i].reshape(ta.shape) for i, k in enumerate(self._names)}

    _names = ("q1", "q2", "s", "q2dot", "sdot")

    @functools.cached_property
    def _fn(self):  # type: ignore[no-untyped-def]
        return vectorize(sp.ImmutableMatrix([getattr(self, k) for k in self._names]), [self.t])


def rp_saturated_closed_form(A: ArrayLike, B: ArrayLike, V1: float, *, exact: bool = True) -> RPClosedForm:
    """Closed forms of the RP robot's motion on segment ``A -> B`` with joint 1 at speed ``V1``.

    Valid as the minimum-time solution when joint 1 is the saturated joint
    along the whole path (check with :func:`min_time_velocity_limited`).

    Parameters
    ----------
    A, B : array_like, shape (2,)
        Endpoints (m), neither at the origin, the segment not through it.
    V1 : float
        Speed of joint 1 (rad/s), > 0.
    exact : bool
        Turn the floats into exact numbers (``nsimplify``) so that sympy can
        simplify, e.g. ``sqrt(3)/2`` stays exact.

    Returns
    -------
    RPClosedForm

    Examples
    --------
    >>> cf = rp_saturated_closed_form([1, 0], [-0.5, np.sqrt(3) / 2], np.radians(40))
    >>> cf.T
    3
    """
    Aa, Ba = v.vector(A, "A", 2), v.vector(B, "B", 2)
    V1f = v.positive(V1, "V1")
    d = Ba - Aa
    L = float(np.hypot(*d))
    if L == 0:
        raise v.InvalidParameterError("B", "must differ from A")
    if abs(Aa[0] * Ba[1] - Aa[1] * Ba[0]) <= 1e-12 * L * max(np.hypot(*Aa), np.hypot(*Ba)):
        raise v.InvalidParameterError("A, B", "the segment's line passes through the origin, where q1 is undefined")
    conv = (lambda x: sp.nsimplify(float(x), [sp.pi], tolerance=1e-12)) if exact else sp.Float
    Ax, Ay, Bx, By = (conv(c) for c in (*Aa, *Ba))
    Vs = conv(V1f)
    t = sp.Symbol("t", nonnegative=True)
    q2, s = sp.symbols("q_2 s", real=True)
    Ls = sp.sqrt((Bx - Ax) ** 2 + (By - Ay) ** 2)
    ux, uy = sp.nsimplify((Bx - Ax) / Ls), sp.nsimplify((By - Ay) / Ls)
    q1A = sp.atan2(Ay, Ax)
    sweep = sp.atan2(Ax * By - Ay * Bx, Ax * Bx + Ay * By)  # signed angle from A to B, |.| < pi
    sigma = sp.sign(sweep)
    q1 = q1A + sigma * Vs * t
    sol = sp.solve([q2 * sp.cos(q1) - (Ax + ux * s), q2 * sp.sin(q1) - (Ay + uy * s)], [q2, s], dict=True)[0]
    q2t = sp.simplify(sol[q2])
    st = sp.simplify(sol[s])
    return RPClosedForm(
        t, q1, q2t, st, sp.simplify(q2t.diff(t)), sp.simplify(st.diff(t)), sp.nsimplify(sp.Abs(sweep) / Vs)
    )
