"""The workspace of a planar RP robot and the longest straight segment inside it.

With ``q1`` in ``[phi_min, phi_max]`` and ``q2`` in ``[r_min, r_max]`` the
robot reaches ``p = q2 (cos q1, sin q1)``: an *annular sector* (a full annulus
when the angular range is a whole turn, a circular sector when ``r_min = 0``).

The longest segment contained in a sector S (:func:`longest_segment`) is the
longest of three candidate families, each finite or solved in closed form:

1. **corner to corner**: the segment between two corners of S (outer corners,
   inner corners, or the apex when ``r_min = 0``), kept when it lies in S;
2. **corner, tangent to the inner circle**: from each corner along each line
   through it tangent to the inner circle (through the origin when
   ``r_min = 0``), extended until it leaves S;
3. **tangent chord**: a chord of the outer circle tangent to the inner one,
   of length ``2 sqrt(r_max^2 - r_min^2)``, when the sector is wide enough to
   hold it (angular width ``>= 2 arccos(r_min / r_max)``).

Why they suffice.  The endpoints of a longest segment lie on the boundary.
If the segment touches nothing inside its span, each endpoint must be a local
maximiser of the distance to the other one along its boundary piece: on a
radial edge the distance is convex (maximal at a corner); on a circle it is
maximal only at the antipode, i.e. with the origin on the segment, which the
inner disk forbids unless ``r_min = 0`` (then it is a diameter, family 3 or 2).
So both endpoints are corners (family 1).  Otherwise the segment touches the
only concave part of the boundary, the inner circle (or the apex when
``r_min = 0``), so it lies on a tangent line.  Along the one-parameter family
of tangent lines each half-length is either ``sqrt(r_max^2 - r_min^2)``
(ending on the outer arc) or ``r_min tan(angle to a radial edge)`` (ending on
an edge), monotone in the tangent angle; the total is maximal where an end
passes through a corner (family 2) or on the constant stretch where both
ends are on the outer arc (family 3).  Touching a straight edge from inside
means running along it: a corner-to-corner segment or a line through the
origin, again in families 1-3.  (Family 2 never strictly wins in practice: in a
convex sector a corner-tangent segment is beaten by a corner-to-corner one,
and a reflex sector always holds the tangent chord.  It is kept because the
argument above needs it and it costs eight ray casts.)  The property test
``tests/test_workspace.py`` compares the result with a brute-force search on
random sectors.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _validate as v

__all__ = ["AnnularSector", "Segment", "longest_segment"]

_TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class AnnularSector:
    """Points ``r (cos phi, sin phi)`` with ``r_min <= r <= r_max`` and ``phi_min <= phi <= phi_max``.

    Parameters
    ----------
    r_min, r_max : float
        Radii (m), ``0 <= r_min < r_max``.
    phi_min, phi_max : float
        Angles (rad), ``0 < phi_max - phi_min <= 2 pi``.

    Examples
    --------
    >>> ws = AnnularSector(0.5, 1.0, 0.0, np.radians(120.0))
    >>> ws.contains([[1.0, 0.0], [0.0, 0.0]]).tolist()
    [True, False]
    """

    r_min: float
    r_max: float
    phi_min: float
    phi_max: float

    def __post_init__(self) -> None:
        lo, hi = v.interval(self.r_min, self.r_max, "q2 range [r_min, r_max]", lower=0.0)
        a, b = v.interval(self.phi_min, self.phi_max, "q1 range [phi_min, phi_max]")
        if b - a > _TWO_PI * (1 + 1e-12):
            raise v.InvalidParameterError(
                "q1 range [phi_min, phi_max]", f"must span at most 2 pi rad (360 deg), got {b - a!r}"
            )
        for name, val in (("r_min", lo), ("r_max", hi), ("phi_min", a), ("phi_max", b)):
            object.__setattr__(self, name, val)

    @property
    def width(self) -> float:
        """Angular width ``phi_max - phi_min`` (rad)."""
        return min(self.phi_max - self.phi_min, _TWO_PI)

    @property
    def full_turn(self) -> bool:
        """True when the sector is a whole annulus (or disk)."""
        return self.width >= _TWO_PI * (1 - 1e-12)

    def _scale(self) -> float:
        return self.r_max

    def contains(self, p: ArrayLike, tol: float = 1e-9) -> NDArray[np.bool_]:
        """Membership of points ``p`` (shape ``(..., 2)``), with tolerance ``tol`` (m)."""
        pa = v.batch(p, "p", 2)
        r = np.hypot(pa[..., 0], pa[..., 1])
        radial = (r >= self.r_min - tol) & (r <= self.r_max + tol)
        if self.full_turn:
            return radial
        phi = np.mod(np.arctan2(pa[..., 1], pa[..., 0]) - self.phi_min, _TWO_PI)
        slack = tol / np.maximum(r, tol)
        angular = (phi <= self.width + slack) | (phi >= _TWO_PI - slack) | (r <= tol)
        return radial & angular

    def corners(self) -> NDArray[np.float64]:
        """Corners of the boundary: outer then inner (or the apex), shape ``(k, 2)``."""
        if self.full_turn:
            return np.empty((0, 2))
        ends = np.array([self.phi_min, self.phi_max])
        dirs = np.stack([np.cos(ends), np.sin(ends)], axis=-1)
        inner = dirs * self.r_min if self.r_min > 0 else np.zeros((1, 2))
        return np.concatenate([dirs * self.r_max, inner])

    def boundary(self, n: int = 200) -> NDArray[np.float64]:
        """A closed polyline along the boundary (outer arc, edge, inner arc, edge), shape ``(k, 2)``.

        For a full annulus the two circles are separated by a row of NaN
        (matplotlib then draws them as two curves).
        """
        n = v.positive_int(n, "n")
        phi = np.linspace(self.phi_min, self.phi_min + self.width, n)
        outer = self.r_max * np.stack([np.cos(phi), np.sin(phi)], axis=-1)
        inner = self.r_min * np.stack([np.cos(phi[::-1]), np.sin(phi[::-1])], axis=-1)
        if self.full_turn:
            return np.concatenate([outer, [[np.nan, np.nan]], inner])
        return np.concatenate([outer, inner, outer[:1]])

    def free_run(self, start: ArrayLike, direction: ArrayLike) -> float:
        """How far one can go from ``start`` along ``direction`` staying in the sector (m).

        Zero when the first step already leaves it.  ``start`` must lie in
        the sector.
        """
        P = v.vector(start, "start", 2)
        u = v.vector(direction, "direction", 2)
        nu = np.hypot(*u)
        if nu == 0:
            raise v.InvalidParameterError("direction", "must be a nonzero vector")
        u = u / nu
        if not self.contains(P):
            raise v.InvalidParameterError("start", f"must lie in the sector, got {P.tolist()}")
        ts = [0.0]
        b = float(P @ u)
        c0 = float(P @ P)
        for rho in (self.r_min, self.r_max):
            disc = b * b - (c0 - rho * rho)
            if disc >= 0:
                ts += [-b - np.sqrt(disc), -b + np.sqrt(disc)]
        if not self.full_turn:
            for phi in (self.phi_min, self.phi_max):
                e = np.array([np.cos(phi), np.sin(phi)])
                den = u[0] * e[1] - u[1] * e[0]
                if abs(den) > 1e-15:
                    ts.append(-(P[0] * e[1] - P[1] * e[0]) / den)
        t = np.unique(np.clip(np.array(ts), 0.0, None))
        t_exit = self._exit_along(P, u, t)
        return float(t_exit)

    def _exit_along(self, P: NDArray[np.float64], u: NDArray[np.float64], t: NDArray[np.float64]) -> float:
        # critical abscissae sorted; S is an interval union along the ray between them
        mids = 0.5 * (t[:-1] + t[1:])
        inside = self.contains(P + mids[:, None] * u, tol=1e-9 * self._scale())
        out = np.flatnonzero(~inside)
        return float(t[out[0]] if out.size else t[-1])


@dataclass(frozen=True)
class Segment:
    """A straight segment ``A -> B`` contained in a workspace.

    Attributes
    ----------
    A, B : ndarray
        Endpoints (m), ``A`` at the smaller polar angle measured from ``phi_min``.
    length : float
        ``|B - A|`` (m).
    family : str
        Which candidate family produced it: ``"corner-corner"``,
        ``"corner-tangent"`` or ``"tangent chord"``.
    touch : ndarray or None
        The point where the segment touches the inner circle (``E`` in the
        exam), or None if it does not.
    """

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    length: float
    family: str
    touch: NDArray[np.float64] | None


def longest_segment(ws: AnnularSector) -> Segment:
    """The longest straight segment contained in an annular sector (exact).

    The candidate families and why they suffice are in the module docstring.
    Ties are broken in favour of corner-to-corner segments, then of the
    first candidate found.

    Parameters
    ----------
    ws : AnnularSector

    Returns
    -------
    Segment

    Examples
    --------
    >>> seg = longest_segment(AnnularSector(0.5, 1.0, 0.0, np.radians(120.0)))
    >>> round(seg.length**2, 12), seg.family, seg.touch.round(4).tolist()
    (3.0, 'corner-corner', [0.25, 0.433])
    """
    if not isinstance(ws, AnnularSector):
        raise v.InvalidParameterError("ws", f"must be an AnnularSector, got {type(ws).__name__}")
    tol = 1e-9 * ws.r_max
    cands: list[tuple[float, str, NDArray[np.float64], NDArray[np.float64]]] = []
    C = ws.corners()
    for i, j in itertools.combinations(range(len(C)), 2):
        d = C[j] - C[i]
        L = float(np.hypot(*d))
        if L > 0 and ws.free_run(C[i], d) >= L - tol:
            cands.append((L, "corner-corner", C[i], C[j]))
    for Ci in C:
        for u in _tangent_directions(Ci, ws.r_min):
            run = ws.free_run(Ci, u)
            if run > 0:
                cands.append((run, "corner-tangent", Ci, Ci + run * u))
    beta = float(np.arccos(ws.r_min / ws.r_max))
    if ws.width >= 2 * beta - 1e-12:
        mid = ws.phi_min + 0.5 * ws.width
        ends = np.array([mid - beta, mid + beta])
        P = ws.r_max * np.stack([np.cos(ends), np.sin(ends)], axis=-1)
        cands.append((2 * ws.r_max * np.sin(beta), "tangent chord", P[0], P[1]))
    best = max(c[0] for c in cands)
    rank = {"corner-corner": 0, "corner-tangent": 1, "tangent chord": 2}
    L, family, A, B = min((c for c in cands if c[0] >= best - tol), key=lambda c: rank[c[1]])
    A, B = sorted((A, B), key=lambda P: _angle_from(ws, P))
    return Segment(np.asarray(A), np.asarray(B), float(np.hypot(*(B - A))), family, _touch(A, B, ws.r_min, tol))


def _tangent_directions(C: NDArray[np.float64], r: float) -> list[NDArray[np.float64]]:
    """Unit directions from C along the lines through C tangent to the circle of radius r."""
    d = float(np.hypot(*C))
    if d == 0:
        return []
    if r == 0:
        return [-C / d]
    phi = np.arctan2(C[1], C[0])
    gamma = np.arccos(min(r / d, 1.0))
    out = []
    for s in (1, -1):
        T = r * np.array([np.cos(phi + s * gamma), np.sin(phi + s * gamma)])
        if np.hypot(*(T - C)) > 1e-12 * d:
            out.append((T - C) / np.hypot(*(T - C)))
        else:  # C on the circle: the tangent at C itself
            out.append(s * np.array([-np.sin(phi), np.cos(phi)]))
    return out


def _angle_from(ws: AnnularSector, P: NDArray[np.float64]) -> float:
    if np.hypot(*P) == 0:
        return -1.0
    return float(np.mod(np.arctan2(P[1], P[0]) - ws.phi_min, _TWO_PI))


def _touch(A: NDArray[np.float64], B: NDArray[np.float64], r: float, tol: float) -> NDArray[np.float64] | None:
    """The foot of the perpendicular from the origin, if it is on the segment at distance r."""
    d = B - A
    t = -float(A @ d) / float(d @ d)
    if r == 0 or not 0.0 <= t <= 1.0:
        return None
    F = A + t * d
    return F if abs(np.hypot(*F) - r) <= 1e3 * tol else None
