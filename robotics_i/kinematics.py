"""Direct, differential and inverse kinematics, derived once with sympy.

A :class:`KinematicModel` holds the symbolic position map ``p = f(q)`` of a
robot (joint symbols ``q``, geometric parameter symbols), from which the
analytic Jacobian ``J = df/dq`` and, for square ``J``, its factored
determinant are derived.  An :class:`Arm` is a model with numbers for its
parameters; its methods evaluate the *same* expressions numerically through
``lambdify(..., cse=True)``, vectorised over any batch of configurations
(shape ``(..., n)``).

Models provided:

* :func:`dh_model` -- any serial chain from a Denavit-Hartenberg table;
* :func:`planar_2r` -- the planar 2R arm (a two-row DH chain, z dropped);
* :func:`planar_rp` -- the planar RP robot in polar form ``p = q2 (cos q1, sin q1)``;
* :func:`anthropomorphic_3r` -- the 3R anthropomorphic arm (elbow type).

Closed-form inverse kinematics: :func:`rp_inverse` and
:func:`anthropomorphic_inverse` (with the shoulder/elbow choice explicit).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from ._lambdify import vectorize

__all__ = [
    "Arm",
    "DHRow",
    "KinematicModel",
    "SingularConfigurationError",
    "UnreachablePointError",
    "anthropomorphic_3r",
    "anthropomorphic_arm",
    "anthropomorphic_inverse",
    "dh_model",
    "dh_transform",
    "planar_2r",
    "planar_2r_arm",
    "planar_rp",
    "planar_rp_arm",
    "rp_inverse",
    "rp_inverse_expression",
    "solve_regular",
]


class SingularConfigurationError(ValueError):
    """The Jacobian is singular (or numerically so) at the given configuration.

    Raised instead of returning ``inf`` or ``NaN`` joint velocities.

    Attributes
    ----------
    q : ndarray
        The configuration, in rad (revolute) or m (prismatic).
    det : float
        ``det J(q)`` there.
    """

    def __init__(self, q: NDArray[np.float64], det: float) -> None:
        super().__init__(f"q: configuration {np.round(q, 6).tolist()} is singular (det J = {det:.3g})")
        self.q = q
        self.det = det


class UnreachablePointError(ValueError):
    """A Cartesian point lies outside the reachable workspace."""


@dataclass(frozen=True)
class DHRow:
    """One row of a Denavit-Hartenberg table (standard convention).

    The homogeneous transform of the row is
    ``Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)``; the joint variable
    replaces ``theta`` for a revolute joint and ``d`` for a prismatic one.

    Parameters
    ----------
    alpha, a, d, theta : float or sympy expression
        Twist (rad), length (m), offset (m) and angle (rad).  ``theta``
        (revolute) or ``d`` (prismatic) is the *offset* added to the joint
        variable.
    joint : {"R", "P"}
        Joint type.

    Examples
    --------
    >>> import sympy as sp
    >>> DHRow(alpha=sp.pi / 2, a=0, d=0, theta=0, joint="R").joint
    'R'
    """

    alpha: object = 0
    a: object = 0
    d: object = 0
    theta: object = 0
    joint: Literal["R", "P"] = "R"

    def __post_init__(self) -> None:
        v.choice(self.joint, "joint", ("R", "P"))


def dh_transform(alpha: object, a: object, d: object, theta: object) -> sp.Matrix:
    """Homogeneous transform of one DH row, ``Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)``.

    Examples
    --------
    >>> dh_transform(0, 1, 0, 0)[0, 3]
    1
    """
    ca, sa = sp.cos(alpha), sp.sin(alpha)
    ct, st = sp.cos(theta), sp.sin(theta)
    return sp.Matrix(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0, sa, ca, d],
            [0, 0, 0, 1],
        ]
    )


@dataclass(frozen=True)
class KinematicModel:
    """Symbolic position kinematics ``p = f(q)`` and everything derived from it.

    Parameters
    ----------
    name : str
        Human-readable name.
    q : tuple of sympy.Symbol
        Joint variables.
    params : tuple of sympy.Symbol
        Geometric parameters; an :class:`Arm` gives them values.
    p : sympy.ImmutableMatrix
        End-effector position, a column vector (2 rows for planar robots).
    joints : str
        Joint types, one letter per joint (``"R"`` or ``"P"``).
    origins : sympy.ImmutableMatrix
        Positions of the base, of each joint's frame and of the end effector,
        one per column (for drawing the arm).

    Examples
    --------
    >>> model = planar_2r()
    >>> model.J.shape
    (2, 2)
    >>> model.det_J
    l1*l2*sin(q2)
    """

    name: str
    q: tuple[sp.Symbol, ...]
    params: tuple[sp.Symbol, ...]
    p: sp.ImmutableMatrix
    joints: str
    origins: sp.ImmutableMatrix
    _cache: dict = field(default_factory=dict, compare=False, repr=False, hash=False)

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.q)

    @property
    def m(self) -> int:
        """Dimension of the task (position) space."""
        return self.p.shape[0]

    def _memo(self, key: str, build):  # type: ignore[no-untyped-def]
        if key not in self._cache:
            self._cache[key] = build()
        return self._cache[key]

    @property
    def J(self) -> sp.ImmutableMatrix:
        """Analytic Jacobian ``df/dq`` (simplified)."""
        return self._memo("J", lambda: sp.ImmutableMatrix(sp.simplify(self.p.jacobian(self.q))))

    @property
    def det_J(self) -> sp.Expr:
        """``det J``, factored (square Jacobians only)."""
        if self.m != self.n:
            raise ValueError(f"{self.name}: J is {self.m}x{self.n}, it has no determinant")
        return self._memo("det", lambda: sp.factor(sp.simplify(self.J.det())))

    def numeric(self, what: Literal["p", "J", "det_J", "origins"]):  # type: ignore[no-untyped-def]
        """Batched numeric function ``g(q_1, ..., q_n, param_1, ...)`` of ``p``, ``J``, ``det_J`` or ``origins``."""
        return self._memo("num_" + what, lambda: vectorize(getattr(self, what), (*self.q, *self.params)))

    def numeric_point(self):  # type: ignore[no-untyped-def]
        """Scalar numeric function ``(q_1, ..., q_n, param_1, ...) -> [*p, *J]`` (``math`` module, one cse)."""
        args = (*self.q, *self.params)
        return self._memo("point_pJ", lambda: sp.lambdify(args, [*self.p, *self.J], modules="math", cse=True))


@dataclass(frozen=True)
class Arm:
    """A kinematic model with numeric parameter values (SI units).

    Parameters
    ----------
    model : KinematicModel
        The symbolic model.
    values : tuple of float
        Parameter values, in the order of ``model.params``.

    Examples
    --------
    >>> arm = planar_2r_arm(1.0, 1.0)
    >>> arm.p([0.0, 0.0]).tolist()
    [2.0, 0.0]
    """

    model: KinematicModel
    values: tuple[float, ...]

    def __post_init__(self) -> None:
        if len(self.values) != len(self.model.params):
            raise v.InvalidParameterError("values", f"needs {len(self.model.params)} numbers, got {len(self.values)}")

    def _eval(self, what: Literal["p", "J", "det_J", "origins"], q: ArrayLike) -> NDArray[np.float64]:
        qa = v.batch(q, "q", self.model.n)
        cols = [qa[..., i] for i in range(self.model.n)]
        return self.model.numeric(what)(*cols, *self.values)

    def p(self, q: ArrayLike) -> NDArray[np.float64]:
        """Direct kinematics ``f(q)``, shape ``(..., m)``."""
        return self._eval("p", q)

    def J(self, q: ArrayLike) -> NDArray[np.float64]:
        """Jacobian ``J(q)``, shape ``(..., m, n)``."""
        return self._eval("J", q)

    def det_J(self, q: ArrayLike) -> NDArray[np.float64]:
        """``det J(q)``, shape ``(...)``."""
        return self._eval("det_J", q)

    def point_kinematics(self):  # type: ignore[no-untyped-def]
        """A fast ``q -> (f(q), J(q))`` for one configuration, without input checks (for inner loops).

        One ``lambdify(..., modules="math", cse=True)`` of ``f`` and ``J`` together, so that their
        common subexpressions are computed once.

        Examples
        --------
        >>> p, J = planar_2r_arm(1.0, 1.0).point_kinematics()(np.array([0.0, np.pi / 2]))
        >>> (p.round(12) + 0.0).tolist(), (J.round(12) + 0.0).tolist()
        ([1.0, 1.0], [[-1.0, -1.0], [1.0, 0.0]])
        """
        m, n = self.model.m, self.model.n
        fn = self.model.numeric_point()
        values = self.values

        def pJ(q: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
            out = fn(*q, *values)
            return np.array(out[:m], dtype=float), np.array(out[m:], dtype=float).reshape(m, n)

        return pJ

    def link_points(self, q: ArrayLike) -> NDArray[np.float64]:
        """Base, joint frames and end effector, shape ``(..., n + 1, m)`` (for drawing the arm)."""
        return np.swapaxes(self._eval("origins", q), -1, -2)

    def solve_J(self, q: ArrayLike, rhs: ArrayLike, *, tol: float = 1e-9) -> NDArray[np.float64]:
        """Solve ``J(q) x = rhs`` for one configuration.

        Raises
        ------
        SingularConfigurationError
            If ``|det J(q)|`` is below ``tol`` times the product of the
            column norms of ``J`` (a scale-free test).
        """
        qa = v.vector(q, "q", self.model.n)
        b = v.vector(rhs, "rhs", self.model.m)
        return solve_regular(self.J(qa), b, qa, tol)


def solve_regular(
    J: NDArray[np.float64], b: NDArray[np.float64], q: NDArray[np.float64], tol: float = 1e-9
) -> NDArray[np.float64]:
    """``J^-1 b`` for a square ``J`` evaluated at ``q``, or :class:`SingularConfigurationError`.

    Singular means ``|det J|`` below ``tol`` times the product of the column norms of ``J`` (a
    scale-free test: 1 for orthogonal columns, 0 for dependent ones).
    """
    det = float(np.linalg.det(J))
    scale = float(np.prod(np.linalg.norm(J, axis=0)))
    if not abs(det) > tol * max(scale, np.finfo(float).tiny):
        raise SingularConfigurationError(np.asarray(q, dtype=float), det)
    return np.linalg.solve(J, b)


def dh_model(name: str, rows: Sequence[DHRow], params: Sequence[sp.Symbol]) -> KinematicModel:
    """Position kinematics of a serial chain from its DH table.

    Parameters
    ----------
    name : str
        Name of the robot.
    rows : sequence of DHRow
        The table, base to tip.  Entries may contain the symbols ``params``.
    params : sequence of sympy.Symbol
        Symbols used in the table for geometric parameters.

    Returns
    -------
    KinematicModel
        With joint symbols ``q1 ... qn`` and ``p`` the origin of the last frame.

    Examples
    --------
    >>> import sympy as sp
    >>> L = sp.Symbol("L", positive=True)
    >>> dh_model("1R", [DHRow(a=L)], [L]).p.T
    Matrix([[L*cos(q1), L*sin(q1), 0]])
    """
    if not rows:
        raise v.InvalidParameterError("rows", "needs at least one DH row")
    q = sp.symbols(f"q1:{len(rows) + 1}", real=True)
    T = sp.eye(4)
    origins = [sp.zeros(3, 1)]
    for qi, row in zip(q, rows, strict=True):
        if row.joint == "R":
            T = T * dh_transform(row.alpha, row.a, row.d, qi + sp.sympify(row.theta))
        else:
            T = T * dh_transform(row.alpha, row.a, qi + sp.sympify(row.d), row.theta)
        origins.append(sp.simplify(T[:3, 3]))
    p = sp.ImmutableMatrix(origins[-1])
    return KinematicModel(
        name, tuple(q), tuple(params), p, "".join(r.joint for r in rows), sp.ImmutableMatrix.hstack(*origins)
    )


@functools.cache
def planar_2r() -> KinematicModel:
    """The planar 2R arm, link lengths ``l1``, ``l2``: a DH chain with ``alpha = 0``, z dropped.

    Examples
    --------
    >>> planar_2r().p.T
    Matrix([[l1*cos(q1) + l2*cos(q1 + q2), l1*sin(q1) + l2*sin(q1 + q2)]])
    """
    l1, l2 = sp.symbols("l1 l2", positive=True)
    chain = dh_model("planar 2R", [DHRow(a=l1), DHRow(a=l2)], [l1, l2])
    return KinematicModel("planar 2R", chain.q, chain.params, chain.p[:2, 0], "RR", chain.origins[:2, :])


@functools.cache
def planar_rp() -> KinematicModel:
    """The planar RP robot: a revolute joint ``q1`` about z, then a prismatic extension ``q2``.

    ``q1`` is the angle of the prismatic axis from the x axis (not the DH
    ``theta1``, which would differ by pi/2), so ``p = q2 (cos q1, sin q1)``.

    Examples
    --------
    >>> planar_rp().J
    Matrix([
    [-q2*sin(q1), cos(q1)],
    [ q2*cos(q1), sin(q1)]])
    """
    q1, q2 = sp.symbols("q1 q2", real=True)
    p = sp.ImmutableMatrix([q2 * sp.cos(q1), q2 * sp.sin(q1)])
    return KinematicModel(
        "planar RP", (q1, q2), (), p, "RP", sp.ImmutableMatrix.hstack(sp.zeros(2, 1), sp.zeros(2, 1), p)
    )


@functools.cache
def anthropomorphic_3r() -> KinematicModel:
    """The 3R anthropomorphic arm: DH rows ``(pi/2, 0, d1)``, ``(0, a2, 0)``, ``(0, a3, 0)``.

    Examples
    --------
    >>> anthropomorphic_3r().det_J
    -a2*a3*(a2*cos(q2) + a3*cos(q2 + q3))*sin(q3)
    """
    a2, a3 = sp.symbols("a2 a3", positive=True)
    d1 = sp.Symbol("d1", real=True)
    rows = [DHRow(alpha=sp.pi / 2, d=d1), DHRow(a=a2), DHRow(a=a3)]
    return dh_model("3R anthropomorphic", rows, [a2, a3, d1])


def planar_2r_arm(l1: float, l2: float) -> Arm:
    """A planar 2R arm with link lengths ``l1``, ``l2`` > 0 (m).

    Examples
    --------
    >>> planar_2r_arm(0.1492, 0.1905).p(np.radians([45.0, -60.0])).round(4).tolist()
    [0.2895, 0.0562]
    """
    return Arm(planar_2r(), (v.positive(l1, "l1"), v.positive(l2, "l2")))


def planar_rp_arm() -> Arm:
    """The planar RP robot (no geometric parameter).

    Examples
    --------
    >>> planar_rp_arm().p([0.0, 1.0]).tolist()
    [1.0, 0.0]
    """
    return Arm(planar_rp(), ())


def anthropomorphic_arm(a2: float, a3: float, d1: float = 0.0) -> Arm:
    """A 3R anthropomorphic arm with link lengths ``a2``, ``a3`` > 0 and shoulder height ``d1`` (m).

    Examples
    --------
    >>> arm = anthropomorphic_arm(1.5, 1.0)
    >>> arm.p([-np.pi / 2, 0.0, np.pi / 6]).round(4).tolist()
    [0.0, -2.366, 0.5]
    """
    return Arm(anthropomorphic_3r(), (v.positive(a2, "a2"), v.positive(a3, "a3"), v.real(d1, "d1")))


@functools.cache
def rp_inverse_expression() -> tuple[tuple[sp.Symbol, sp.Symbol], sp.ImmutableMatrix]:
    """Symbolic inverse kinematics of the planar RP robot: ``((p_x, p_y), [atan2(p_y, p_x), |p|])``.

    Examples
    --------
    >>> (px, py), q = rp_inverse_expression()
    >>> q.T
    Matrix([[atan2(p_y, p_x), sqrt(p_x**2 + p_y**2)]])
    """
    px, py = sp.symbols("p_x p_y", real=True)
    return (px, py), sp.ImmutableMatrix([sp.atan2(py, px), sp.sqrt(px**2 + py**2)])


@functools.cache
def _rp_inverse_fn():  # type: ignore[no-untyped-def]
    syms, expr = rp_inverse_expression()
    return vectorize(expr, syms)


def rp_inverse(p: ArrayLike) -> NDArray[np.float64]:
    """Inverse kinematics of the planar RP robot, ``q = (atan2(py, px), |p|)``.

    The positive extension ``q2 > 0`` is chosen; ``q1`` is in ``(-pi, pi]``.

    Parameters
    ----------
    p : array_like, shape (..., 2)
        Cartesian points (m), none at the origin.

    Returns
    -------
    ndarray, shape (..., 2)

    Examples
    --------
    >>> rp_inverse([-0.5, np.sqrt(3) / 2]).round(6).tolist()
    [2.094395, 1.0]
    """
    pa = v.batch(p, "p", 2)
    if np.any(np.hypot(pa[..., 0], pa[..., 1]) == 0.0):
        raise UnreachablePointError("p: the origin has no unique RP inverse (q1 undefined)")
    return _rp_inverse_fn()(pa[..., 0], pa[..., 1])


@functools.cache
def _anthropomorphic_inverse_fns():  # type: ignore[no-untyped-def]
    px, py, pz = sp.symbols("p_x p_y p_z", real=True)
    a2, a3, d1 = anthropomorphic_3r().params
    sig_s, sig_e = sp.symbols("sigma_s sigma_e")  # +1 or -1
    rho = sig_s * sp.sqrt(px**2 + py**2)  # horizontal coordinate in the arm's plane
    h = pz - d1
    c3 = (rho**2 + h**2 - a2**2 - a3**2) / (2 * a2 * a3)
    # |1 - c3^2|: equal to 1 - c3^2 inside the shell; at its boundary, where
    # rounding can push |c3| past 1, it keeps q3 finite (the boundary itself
    # is checked beforehand and rejected when really outside)
    s3 = sig_e * sp.sqrt(sp.Abs(1 - c3**2))
    q1 = sp.atan2(sig_s * py, sig_s * px)
    q3 = sp.atan2(s3, c3)
    q2 = sp.atan2(h, rho) - sp.atan2(a3 * s3, a2 + a3 * c3)
    args = (px, py, pz, a2, a3, d1, sig_s, sig_e)
    return vectorize(c3, args), vectorize(sp.ImmutableMatrix([q1, q2, q3]), args)


def anthropomorphic_inverse(
    p: ArrayLike,
    arm: Arm,
    *,
    shoulder: Literal["front", "back"] = "front",
    elbow: Literal["down", "up"] = "down",
) -> NDArray[np.float64]:
    """Closed-form inverse kinematics of the 3R anthropomorphic arm.

    Four solutions exist for a regular point; the choice is explicit:

    * ``shoulder="front"``: ``q1 = atan2(py, px)`` (the arm faces the point);
      ``"back"``: ``q1 = atan2(-py, -px)`` (it reaches over the shoulder).
    * ``elbow="down"``: ``sin q3 >= 0``; ``"up"``: ``sin q3 <= 0``.  With the
      shoulder in front, ``sin q3 > 0`` puts the elbow below the line from the
      shoulder to the end effector.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        End-effector positions (m).
    arm : Arm
        An arm made by :func:`anthropomorphic_arm`.
    shoulder, elbow : str
        Branch choice, as above.

    Returns
    -------
    ndarray, shape (..., 3)
        Joint angles (rad), ``q2`` and ``q3`` in ``(-pi, pi]`` up to ``2 pi``.

    Raises
    ------
    UnreachablePointError
        If a point is outside the reachable shell ``|a2 - a3| <= r <= a2 + a3``
        or on the axis of joint 1 (where ``q1`` is undefined).

    Examples
    --------
    >>> arm = anthropomorphic_arm(1.5, 1.0)
    >>> q = anthropomorphic_inverse([0.0, -2.3660254, 0.5], arm)
    >>> (np.degrees(q).round(3) + 0.0).tolist()
    [-90.0, 0.0, 30.0]
    """
    if arm.model is not anthropomorphic_3r():
        raise v.InvalidParameterError("arm", "must be made by anthropomorphic_arm()")
    v.choice(shoulder, "shoulder", ("front", "back"))
    v.choice(elbow, "elbow", ("down", "up"))
    pa = v.batch(p, "p", 3)
    c3_fn, q_fn = _anthropomorphic_inverse_fns()
    sig_s = 1.0 if shoulder == "front" else -1.0
    sig_e = 1.0 if elbow == "down" else -1.0
    cols = (pa[..., 0], pa[..., 1], pa[..., 2], *arm.values, sig_s, sig_e)
    if np.any(np.hypot(pa[..., 0], pa[..., 1]) == 0.0):
        raise UnreachablePointError("p: a point on the axis of joint 1 has no unique q1")
    cos3 = c3_fn(*cols)
    if np.any(np.abs(cos3) > 1.0 + 1e-12):
        a2, a3, _ = arm.values
        raise UnreachablePointError(
            f"p: outside the reachable shell {abs(a2 - a3):g} m <= |p - shoulder| <= {a2 + a3:g} m"
        )
    return q_fn(*cols)
