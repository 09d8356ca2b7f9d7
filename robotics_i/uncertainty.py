"""Joint measurement resolution mapped to Cartesian position uncertainty.

An incremental encoder with ``N`` pulses per turn resolves the joint angle to
one pulse, ``2 pi / N`` rad (``2 pi / (4 N)`` when both edges of both
channels are counted, quadrature x4).  Around a nominal configuration
``q_hat`` the position error is, to first order, ``dp = J(q_hat) dq`` with
``dq`` anywhere in the box ``|dq_i| <= r_i``.

The worst case of ``|dp|`` over that box is found *exactly* by enumerating
the ``2^n`` vertices of the box: ``dq -> |J dq|`` is convex (a norm composed
with a linear map) and a convex function on a polytope attains its maximum at
a vertex.  The exact nonlinear displacement ``f(q_hat + dq) - f(q_hat)`` is
evaluated at the same vertices as a check of the linearisation, from the
model's cancellation-free increment, so that it keeps full precision however
fine the encoders.

``f(q_hat)``, ``J(q_hat)`` and (up to :data:`MAX_PRECISE_JOINTS` joints) the
increments are evaluated to the last digit (:meth:`robotics_i.kinematics.Arm.precise`),
with an angle that rounds a multiple of ``pi / 2`` taken as that multiple: at
a folded elbow of equal links the first column of ``J`` vanishes, and the
rounding of 180 deg to radians (or the cancellation in
``l1 sin q1 + l2 sin(q1 + q2)``) would leave ``1e-16`` of it, which a coarse
first encoder multiplies by up to ``2 pi``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from .kinematics import Arm
from .tolerances import MAX_PULSES

__all__ = [
    "MAX_PRECISE_JOINTS",
    "Corner",
    "UncertaintyResult",
    "encoder_resolution",
    "image_polygon",
    "worst_case_error",
]


def encoder_resolution(pulses: ArrayLike, quadrature: int = 1) -> NDArray[np.float64]:
    """Angular resolution ``2 pi / (quadrature N)`` of incremental encoders (rad).

    Parameters
    ----------
    pulses : array_like of int
        Pulses per turn ``N`` of each encoder, integers from 1 to
        :data:`~robotics_i.tolerances.MAX_PULSES`.
    quadrature : {1, 2, 4}
        Counts per pulse: 1 (one edge of one channel), 2 or 4 (both edges of
        both channels).

    Returns
    -------
    ndarray
        One resolution per encoder, in rad.

    Examples
    --------
    >>> encoder_resolution([8192, 4096]).round(6).tolist()
    [0.000767, 0.001534]
    """
    v.choice(quadrature, "quadrature", (1, 2, 4))
    counts = np.atleast_1d(np.asarray(pulses, dtype=object))
    if counts.ndim != 1:
        raise v.InvalidParameterError("pulses", "must be a list of pulse counts per turn")
    n = np.array([v.positive_int(c, f"pulses[{i}]", MAX_PULSES) for i, c in enumerate(counts)], dtype=float)
    return 2.0 * np.pi / (quadrature * n)


@dataclass(frozen=True)
class Corner:
    """One vertex ``dq = signs * r`` of the joint-resolution box and its image.

    Attributes
    ----------
    signs : tuple of int
        +1 or -1 per joint.
    dq : ndarray
        Joint displacement (rad).
    dp : ndarray
        Linearised Cartesian displacement ``J(q_hat) dq`` (m).
    norm : float
        ``|dp|`` (m).
    dp_nonlinear : ndarray
        Exact displacement ``f(q_hat + dq) - f(q_hat)`` (m).
    norm_nonlinear : float
        Its norm (m).
    """

    signs: tuple[int, ...]
    dq: NDArray[np.float64]
    dp: NDArray[np.float64]
    norm: float
    dp_nonlinear: NDArray[np.float64]
    norm_nonlinear: float


@dataclass(frozen=True)
class UncertaintyResult:
    """Worst-case Cartesian position uncertainty at a nominal configuration.

    Attributes
    ----------
    q_hat : ndarray
        Nominal configuration (rad).
    p_hat : ndarray
        Nominal position ``f(q_hat)`` (m).
    J : ndarray
        ``J(q_hat)``.
    resolution : ndarray
        Half-widths ``r`` of the joint box (rad).
    corners : tuple of Corner
        All ``2^n`` vertices, signs in lexicographic order (+ before -).
    worst : Corner
        The vertex of largest linearised ``|dp|``.
    max_norm : float
        ``max |J dq|`` over the box (m), exact.
    max_norm_nonlinear : float
        ``max |f(q_hat + dq) - f(q_hat)|`` over the box vertices (m).
    """

    q_hat: NDArray[np.float64]
    p_hat: NDArray[np.float64]
    J: NDArray[np.float64]
    resolution: NDArray[np.float64]
    corners: tuple[Corner, ...]
    worst: Corner
    max_norm: float
    max_norm_nonlinear: float


#: Most joints for which the nonlinear displacement at every corner of the joint box is evaluated to the last
#: digit (:meth:`~robotics_i.kinematics.Arm.precise`, 2^n evaluations); beyond, in floating point.
MAX_PRECISE_JOINTS = 6


def worst_case_error(arm: Arm, q_hat: ArrayLike, resolution: ArrayLike) -> UncertaintyResult:
    """Exact worst case of ``|J(q_hat) dq|`` over ``|dq_i| <= resolution_i``.

    Parameters
    ----------
    arm : Arm
        The robot.
    q_hat : array_like, shape (n,)
        Nominal configuration (rad).
    resolution : array_like, shape (n,)
        Half-width of the joint uncertainty box per joint, each > 0.

    Returns
    -------
    UncertaintyResult

    Examples
    --------
    >>> from robotics_i.kinematics import planar_2r_arm
    >>> arm = planar_2r_arm(0.1492, 0.1905)
    >>> r = encoder_resolution([8192, 4096])
    >>> res = worst_case_error(arm, np.radians([45.0, -60.0]), r)
    >>> round(res.max_norm * 1e3, 4), res.worst.signs
    (0.5054, (1, 1))
    """
    n = arm.model.n
    q = v.vector(q_hat, "q_hat", n)
    r = v.vector(resolution, "resolution", n)
    if np.any(r <= 0):
        raise v.InvalidParameterError("resolution", f"each entry must be > 0, got {r.tolist()}")
    p_hat = arm.precise("p", q)
    Jq = arm.precise("J", q)  # to the last digit: a folded elbow cancels l1 sin q1 + l2 sin(q1 + q2)
    signs = np.array(list(itertools.product((1, -1), repeat=n)), dtype=float)
    dq = signs * r
    dp = dq @ Jq.T
    if n <= MAX_PRECISE_JOINTS:
        dp_nl = np.array([arm.precise("dp", q, d) for d in dq])
    else:  # 2^n corners: in floating point, from the cancellation-free increment
        dp_nl = arm.dp(np.broadcast_to(q, dq.shape), dq)
    norms = np.linalg.norm(dp, axis=1)
    norms_nl = np.linalg.norm(dp_nl, axis=1)
    corners = tuple(
        Corner(
            tuple(int(s) for s in signs[k]),
            dq[k],
            dp[k],
            float(norms[k]),
            dp_nl[k],
            float(norms_nl[k]),
        )
        for k in range(len(signs))
    )
    k_max = int(np.argmax(norms))
    return UncertaintyResult(q, p_hat, Jq, r, corners, corners[k_max], float(norms[k_max]), float(norms_nl.max()))


def image_polygon(J: ArrayLike, resolution: ArrayLike) -> NDArray[np.float64]:
    """The image ``{J dq : |dq_i| <= r_i}`` of the joint box under a 2-row ``J``.

    The image of a box under a linear map is a convex polygon whose vertices are images of box vertices:
    for two joints the parallelogram ``J (+-r_1, +-r_2)`` in the order of its sides, for more joints their
    convex hull (``scipy.spatial.ConvexHull``).

    Parameters
    ----------
    J : array_like, shape (2, n)
        A planar Jacobian.
    resolution : array_like, shape (n,)
        Box half-widths.

    Returns
    -------
    ndarray, shape (k, 2)
        Polygon vertices in counter-clockwise order (not repeated).

    Examples
    --------
    >>> image_polygon(np.eye(2), [1.0, 2.0]).tolist()
    [[1.0, 2.0], [-1.0, 2.0], [-1.0, -2.0], [1.0, -2.0]]
    """
    Ja = np.asarray(J, dtype=float)
    if Ja.ndim != 2 or Ja.shape[0] != 2 or not np.all(np.isfinite(Ja)):
        raise v.InvalidParameterError("J", f"must be a finite 2 x n matrix, got shape {Ja.shape}")
    r = v.vector(resolution, "resolution", Ja.shape[1])
    if Ja.shape[1] == 2:
        pts = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * r @ Ja.T  # the sides of the box, in order
        return pts if np.linalg.det(Ja) >= 0 else pts[::-1]
    from scipy.spatial import ConvexHull

    pts = np.array(list(itertools.product((1, -1), repeat=Ja.shape[1])), dtype=float) * r @ Ja.T
    return pts[ConvexHull(pts).vertices]
