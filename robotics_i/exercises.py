"""The three exercises, composed from the concept modules.

Each ``solve_exN`` takes data of the exam's kind (default: the exam's own,
from :mod:`robotics_i.exam`) and returns a frozen result with everything the
exercise asks for.  They are general: any data of the same kind works.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from . import _validate as v
from .control import (
    CartesianTrajectory,
    ClosedLoopRun,
    linear_trajectory,
    minimal_gains,
    simulate,
)
from .exam import EX1, EX2, EX3, Ex1Data, Ex2Data, Ex3Data
from .kinematics import Arm, anthropomorphic_arm, planar_2r_arm, planar_rp_arm, rp_inverse_expression
from .timing import JointPath, MinTimeResult, RPClosedForm, min_time_velocity_limited, rp_saturated_closed_form
from .uncertainty import UncertaintyResult, encoder_resolution, worst_case_error
from .workspace import AnnularSector, Segment, longest_segment

__all__ = ["Ex1Result", "Ex2Result", "Ex3Result", "path_reach", "rp_line_path", "solve_ex1", "solve_ex2", "solve_ex3"]


# ------------------------------------------------------------------------ exercise 1


@dataclass(frozen=True)
class Ex1Result:
    """Exercise 1 solved: the arm and the worst-case uncertainty at ``theta_hat``."""

    data: Ex1Data
    arm: Arm
    uncertainty: UncertaintyResult


def solve_ex1(data: Ex1Data = EX1) -> Ex1Result:
    """Worst-case Cartesian uncertainty of a 2R arm from its encoder resolutions.

    Examples
    --------
    >>> round(solve_ex1().uncertainty.max_norm * 1e3, 4)
    0.5054
    """
    arm = planar_2r_arm(data.l1, data.l2)
    r = encoder_resolution(data.pulses, data.quadrature)
    return Ex1Result(data, arm, worst_case_error(arm, data.theta_hat, r))


# ------------------------------------------------------------------------ exercise 2


def rp_line_path(A: NDArray[np.float64], B: NDArray[np.float64], q1_A: float) -> JointPath:
    """The RP robot's joint path along the segment ``A -> B``, by arc length ``s``.

    The symbolic inverse kinematics (:func:`~robotics_i.kinematics.rp_inverse_expression`) is applied
    to ``p(s)`` seen from a frame turned by ``q1_A`` (the angle of ``A`` in the joint range), so that
    ``q1(s)`` is continuous from ``q1_A`` even where the path crosses the angle ``pi``.

    Examples
    --------
    >>> path = rp_line_path(np.array([1.0, 0.0]), np.array([0.0, 1.0]), 0.0)
    >>> path.q_of(np.sqrt(2)).round(6).tolist()
    [1.570796, 1.0]
    """
    s = sp.Symbol("s", real=True)
    L = float(np.hypot(*(B - A)))
    u = (B - A) / L
    px, py = A[0] + u[0] * s, A[1] + u[1] * s
    c, sn = np.cos(q1_A), np.sin(q1_A)
    (x, y), ik = rp_inverse_expression()
    q = ik.subs({x: c * px + sn * py, y: -sn * px + c * py}, simultaneous=True)
    return JointPath(s, sp.ImmutableMatrix([q1_A + q[0], q[1]]), L)


@dataclass(frozen=True)
class Ex2Result:
    """Exercise 2 solved.

    Attributes
    ----------
    workspace : AnnularSector
    segment : Segment
        The longest straight path ``A -> B``.
    q_A, q_E, q_B : ndarray
        Joint coordinates at ``A``, at the touch point ``E`` (or the midpoint
        when the segment does not touch the inner circle) and at ``B``.
    timing : MinTimeResult
        Minimum-time motion under the velocity limits.
    max_abs_qdot : ndarray
        Largest ``|qdot_i|`` along the motion.
    min_path_speed : float
        Smallest ``sdot`` (m/s).
    closed_form : RPClosedForm or None
        When joint 1 is saturated along the whole path.
    closed_form_deviation : float or None
        Largest difference between the closed forms and the numeric timing
        over ``q2``, ``s`` (m) and their rates (m/s).
    """

    data: Ex2Data
    arm: Arm
    workspace: AnnularSector
    segment: Segment
    path: JointPath
    q_A: NDArray[np.float64]
    q_E: NDArray[np.float64]
    q_B: NDArray[np.float64]
    timing: MinTimeResult
    max_abs_qdot: NDArray[np.float64]
    min_path_speed: float
    closed_form: RPClosedForm | None
    closed_form_deviation: float | None


def solve_ex2(data: Ex2Data = EX2, *, closed_form: bool = True) -> Ex2Result:
    """Longest straight path in the RP workspace and its minimum-time motion.

    Parameters
    ----------
    data : Ex2Data
    closed_form : bool
        Also derive the sympy closed forms when joint 1 is saturated along
        the whole path (about 0.5 s).

    Examples
    --------
    >>> res = solve_ex2(closed_form=False)
    >>> round(res.segment.length, 4), round(res.timing.T, 9)
    (1.7321, 3.0)
    """
    from scipy import optimize

    lo, hi = data.q2_range
    if not float(lo) > 0:
        raise v.InvalidParameterError("q2_range", f"LO must be > 0 (at q2 = 0 the angle q1 is undefined), got {lo!r}")
    ws = AnnularSector(lo, hi, *data.q1_range)
    V = v.vector(data.V, "V", 2)
    if np.any(V <= 0):
        raise v.InvalidParameterError("V", f"both velocity limits must be > 0, got {V.tolist()}")
    seg = longest_segment(ws)
    q1_A = ws.phi_min + float(np.mod(np.arctan2(seg.A[1], seg.A[0]) - ws.phi_min, 2 * np.pi))
    path = rp_line_path(seg.A, seg.B, q1_A)
    timing = min_time_velocity_limited(path, V)
    s_grid = np.unique(np.concatenate([np.linspace(0.0, path.L, 4001), timing.breaks]))
    sd = timing.sdot_max(s_grid)
    qdot = np.abs(path.dq_of(s_grid)) * sd[:, None]
    i_min = int(np.argmin(sd))
    lo_s, hi_s = s_grid[max(i_min - 1, 0)], s_grid[min(i_min + 1, s_grid.size - 1)]
    opt = optimize.minimize_scalar(lambda x: float(timing.sdot_max(x)), bounds=(lo_s, hi_s), method="bounded",
                                   options={"xatol": 1e-12})  # fmt: skip
    E = seg.touch if seg.touch is not None else 0.5 * (seg.A + seg.B)
    s_E = float(np.hypot(*(E - seg.A)))
    q_A, q_E, q_B = path.q_of(np.array([0.0, s_E, path.L]))
    cf = dev = None
    if closed_form and timing.saturated_fraction[0] == 1.0:
        cf = rp_saturated_closed_form(seg.A, seg.B, V[0])
        t = np.linspace(0.0, timing.T, 301)
        num = timing.sample(t)
        ana = cf.evaluate(t)
        dev = float(max(
            np.abs(ana["q2"] - num.q[:, 1]).max(), np.abs(ana["s"] - num.s).max(),
            np.abs(ana["q2dot"] - num.qdot[:, 1]).max(), np.abs(ana["sdot"] - num.sdot).max(),
        ))  # fmt: skip
    return Ex2Result(
        data, planar_rp_arm(), ws, seg, path, q_A, q_E, q_B, timing,
        qdot.max(axis=0), min(float(opt.fun), float(sd.min())), cf, dev,
    )  # fmt: skip


# ------------------------------------------------------------------------ exercise 3


@dataclass(frozen=True)
class Ex3Result:
    """Exercise 3 solved.

    Attributes
    ----------
    traj : CartesianTrajectory
        The desired motion ``p_d(t)``.
    p0, e0 : ndarray
        Initial position ``f(theta(0))`` and error ``p_d(0) - p0`` (m).
    deadline : float
        ``deadline_fraction_of_T * T`` (s).
    k_min : tuple of float or None
        Smallest gain per axis (1/s); None where any positive gain works.
    K : ndarray
        Gains used in the simulation: ``k_min`` on constrained axes, and
        the same value on free ones.
    run : ClosedLoopRun
        The continuous-time closed loop with ``K`` over ``[0, T]``.
    e_ratio_at_deadline : float
        ``|e(deadline)| / |e(0)|`` from the simulation.
    path_dist_z0 : float
        Smallest distance of the *desired* path from the axis of joint 1 (m).
    path_reach : tuple of float
        Smallest and largest distance of the desired path from the shoulder (m); the reach boundaries,
        where ``sin q3 = 0``, are ``|a2 - a3|`` and ``a2 + a3``.
    joints_move : tuple of bool
        Whether each joint moves during the task.
    joints_at_rest_at_start : tuple of bool
        Whether each joint's commanded velocity is zero at ``t = 0``.
    """

    data: Ex3Data
    arm: Arm
    traj: CartesianTrajectory
    q0: NDArray[np.float64]
    p0: NDArray[np.float64]
    e0: NDArray[np.float64]
    deadline: float
    k_min: tuple[float | None, ...]
    K: NDArray[np.float64]
    run: ClosedLoopRun
    e_ratio_at_deadline: float
    path_dist_z0: float
    path_reach: tuple[float, float]
    joints_move: tuple[bool, ...]
    joints_at_rest_at_start: tuple[bool, ...]


def _segment_distance_to_z(A: NDArray[np.float64], B: NDArray[np.float64]) -> float:
    """Distance from the z axis of the segment A-B (its xy projection to the origin)."""
    a, d = A[:2], (B - A)[:2]
    dd = float(d @ d)
    t = 0.0 if dd == 0 else float(np.clip(-(a @ d) / dd, 0.0, 1.0))
    return float(np.hypot(*(a + t * d)))


def path_reach(traj: CartesianTrajectory) -> tuple[float, float]:
    """Smallest and largest distance of the straight path ``A -> B`` from the shoulder (the origin), exact.

    The distance to a point is convex along a segment: largest at an end, smallest at the foot of the
    perpendicular from the origin (or at an end when the foot falls outside).

    Examples
    --------
    >>> from robotics_i.control import linear_trajectory
    >>> [round(r, 4) for r in path_reach(linear_trajectory([0, -2, 0.5], [1, 0, 0.5], 0.5, 5.0))]
    [1.0247, 2.0616]
    """
    d = traj.direction
    t = float(np.clip(-(traj.A @ d), 0.0, traj.profile.L))
    ends = (float(np.linalg.norm(traj.A)), float(np.linalg.norm(traj.B)))
    return float(np.linalg.norm(traj.A + t * d)), max(ends)


def _check_reachable(traj: CartesianTrajectory, a2: float, a3: float) -> tuple[float, float]:
    """The whole path must lie strictly inside the shell ``|a2 - a3| < |p| < a2 + a3``; returns its reach."""
    lo, hi = abs(a2 - a3), a2 + a3
    for name, P in (("A", traj.A), ("B", traj.B)):
        r = float(np.linalg.norm(P))
        if not lo < r < hi:
            raise v.InvalidParameterError(
                name, f"outside the workspace: needs {lo:g} < |{name}| < {hi:g} m, got {r:.4g}"
            )
    reach = path_reach(traj)
    if not reach[0] > lo:
        raise v.InvalidParameterError("A, B", f"the path enters the inner hole |p| <= {lo:g} m of the workspace")
    return reach


def solve_ex3(data: Ex3Data = EX3, *, n_samples: int = 1001) -> Ex3Result:
    """Kinematic control of the 3R arm along a trapezoidal straight path.

    Raises
    ------
    SingularConfigurationError
        If ``theta(0)`` or the controlled motion meets a singularity.

    Examples
    --------
    >>> res = solve_ex3(n_samples=101)
    >>> round(res.k_min[1], 4), res.k_min[0] is None
    (2.6209, True)
    """
    arm = anthropomorphic_arm(data.a2, data.a3)
    traj = linear_trajectory(data.A, data.B, data.v_max, data.a_max)
    reach = _check_reachable(traj, data.a2, data.a3)
    q0 = v.vector(data.theta0, "theta0", 3)
    r = v.in_open_interval(data.deadline_fraction_of_T, "deadline_fraction_of_T", 0.0, 1.0)
    T = traj.profile.T
    td = r * T
    p0 = arm.p(q0)
    e0 = traj.p_d(0.0) - p0
    k_min = minimal_gains(e0, data.fraction, td)
    k_used = [k for k in k_min if k is not None] or list(minimal_gains([1.0], data.fraction, td))
    K = np.array([k_used[0] if k is None else k for k in k_min])
    n = max(v.positive_int(n_samples, "n_samples"), 3)
    run = simulate(arm, traj, K, q0, n_samples=n, extra_times=[td])  # sampled exactly at the deadline too
    e_td = run.e[np.searchsorted(run.t, td)]
    n0 = float(np.linalg.norm(e0))
    ratio = float(np.linalg.norm(e_td) / n0) if n0 > 0 else 0.0
    scale = np.abs(run.qdot).max()
    moves = tuple(bool(x > 1e-9 * max(scale, 1.0)) for x in np.abs(run.qdot).max(axis=0))
    rest0 = tuple(bool(abs(x) <= 1e-12 * max(scale, 1.0)) for x in run.qdot[0])
    return Ex3Result(
        data, arm, traj, q0, p0, e0, td, k_min, K, run, ratio,
        _segment_distance_to_z(traj.A, traj.B), reach, moves, rest0,
    )  # fmt: skip
