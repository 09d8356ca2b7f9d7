"""The RP workspace and its longest straight segment, against an independent brute-force search."""

import mpmath
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from robotics_i._validate import InvalidParameterError
from robotics_i.tolerances import EXACT_REL, TIE_REL
from robotics_i.workspace import AnnularSector, longest_segment, polar_line


def inside(ws, P, tol=1e-9):
    """Independent membership test in polar coordinates."""
    r = np.hypot(P[..., 0], P[..., 1])
    phi = np.mod(np.arctan2(P[..., 1], P[..., 0]) - ws.phi_min, 2 * np.pi)
    width = ws.phi_max - ws.phi_min
    ang = (phi <= width + 1e-9) | (phi >= 2 * np.pi - 1e-9) | (r < 1e-12) | (width >= 2 * np.pi - 1e-12)
    return (r >= ws.r_min - tol) & (r <= ws.r_max + tol) & ang


def boundary_points(ws, n=48):
    w = ws.phi_max - ws.phi_min
    phi = ws.phi_min + np.linspace(0, w, n)
    arcs = [ws.r_max * np.c_[np.cos(phi), np.sin(phi)], ws.r_min * np.c_[np.cos(phi), np.sin(phi)]]
    edges = []
    if w < 2 * np.pi - 1e-12:
        rr = np.linspace(ws.r_min, ws.r_max, n // 3)
        for a in (ws.phi_min, ws.phi_max):
            edges.append(np.c_[rr * np.cos(a), rr * np.sin(a)])
    return np.concatenate(arcs + edges)


def brute_force_longest(ws, n=48, samples=240):
    P = boundary_points(ws, n)
    i, j = np.triu_indices(len(P), 1)
    a, b = P[i], P[j]
    lam = np.linspace(0, 1, samples)
    pts = a[:, None, :] + lam[None, :, None] * (b - a)[:, None, :]
    ok = inside(ws, pts).all(axis=1)
    lengths = np.linalg.norm(b - a, axis=1)
    return lengths[ok].max() if ok.any() else 0.0


sectors = st.builds(
    lambda rmin, w, phi0, rmax: AnnularSector(rmin * rmax, rmax, phi0, phi0 + w),
    st.one_of(st.just(0.0), st.floats(0.0, 0.95)),
    st.one_of(st.just(2 * np.pi), st.floats(0.05, 2 * np.pi)),
    st.floats(-np.pi, np.pi),
    st.floats(0.2, 3.0),
)


@settings(max_examples=80)
@given(ws=sectors)
@example(ws=AnnularSector(0.5, 1.0, 0.0, np.radians(120)))  # the exam's
@example(ws=AnnularSector(0.5, 1.0, 0.0, np.radians(100)))  # narrower than 2 arccos(r/R): corner to corner
@example(ws=AnnularSector(0.5, 1.0, 0.0, np.radians(70)))  # the outer chord still clears the inner circle
@example(ws=AnnularSector(0.9, 1.0, 0.0, np.radians(40)))  # narrower than arccos(r/R): the diagonal
@example(ws=AnnularSector(0.3, 1.0, 0.0, 4.0))  # reflex, tangent family
@example(ws=AnnularSector(0.9, 1.0, 0.0, 0.3))  # thin: outer to inner corner
@example(ws=AnnularSector(0.0, 1.0, 0.0, 3.5))  # circular sector wider than pi: a diameter
@example(ws=AnnularSector(0.6, 1.0, 0.5, 0.5 + 2 * np.pi))  # full annulus
def test_longest_segment_is_contained_and_not_beaten_by_brute_force(ws):
    seg = longest_segment(ws)
    lam = np.linspace(0, 1, 4001)
    pts = seg.A + lam[:, None] * (seg.B - seg.A)
    assert inside(ws, pts, tol=1e-7 * ws.r_max).all(), "the segment leaves the workspace"
    assert seg.length == pytest.approx(np.linalg.norm(seg.B - seg.A))
    brute = brute_force_longest(ws)
    assert brute <= seg.length + 2e-3 * ws.r_max, f"brute force found {brute}, ours {seg.length} ({seg.family})"
    assert seg.length <= brute + 0.15 * ws.r_max  # the grid finds something close
    # the path as seen from the base is the same segment
    ln = seg.line
    assert ln.L == pytest.approx(seg.length, rel=1e-12)
    assert np.allclose(ln.point([ln.x_A, ln.x_B]), [seg.A, seg.B], atol=1e-12 * ws.r_max)


def test_exam_segment_joins_the_outer_corners_and_touches_the_inner_circle():
    seg = longest_segment(AnnularSector(0.5, 1.0, 0.0, np.radians(120)))
    assert np.allclose(seg.A, [1, 0]) and np.allclose(seg.B, [-0.5, np.sqrt(3) / 2])
    assert seg.touch is not None and np.allclose(seg.touch, 0.5 * np.array([np.cos(np.pi / 3), np.sin(np.pi / 3)]))


def test_closed_form_families():
    # full annulus: a chord tangent to the inner circle
    seg = longest_segment(AnnularSector(0.6, 1.0, 0.0, 2 * np.pi))
    assert seg.length == pytest.approx(2 * np.sqrt(1 - 0.36)) and seg.family == "tangent chord"
    # a narrow sector: the chord between the outer corners
    seg = longest_segment(AnnularSector(0.1, 2.0, 0.2, 0.2 + np.pi / 3))
    assert seg.length == pytest.approx(2.0) and seg.family == "corner-corner"
    # a disk: the diameter
    assert longest_segment(AnnularSector(0.0, 1.5, 0.0, 2 * np.pi)).length == pytest.approx(3.0)


def test_membership_and_boundary():
    ws = AnnularSector(0.5, 1.0, 0.0, np.radians(120))
    assert ws.contains([[0.75, 0.0], [0.0, 0.75], [-0.75, 0.0], [0.2, 0.0]]).tolist() == [True, True, False, False]
    b = ws.boundary(50)
    assert np.allclose(b[0], b[-1]) and inside(ws, b, tol=1e-12).all()
    assert ws.corners().shape == (4, 2)
    assert AnnularSector(0.0, 1.0, 0.0, 1.0).corners().shape == (3, 2)


@pytest.mark.parametrize(
    "args, name",
    [
        ((1.0, 0.5, 0.0, 1.0), "q2 range [r_min, r_max]"),
        ((-0.1, 0.5, 0.0, 1.0), "q2 range [r_min, r_max]"),
        ((0.1, 0.5, 1.0, 1.0), "q1 range [phi_min, phi_max]"),
        ((0.1, 0.5, 0.0, 7.0), "q1 range [phi_min, phi_max]"),
        ((0.1, "x", 0.0, 1.0), "q2 range [r_min, r_max] (high end)"),
    ],
)
def test_bad_sector_names_the_parameter(args, name):
    with pytest.raises(InvalidParameterError) as info:
        AnnularSector(*args)
    assert info.value.parameter == name


def test_longest_segment_needs_a_sector():
    with pytest.raises(InvalidParameterError, match="ws"):
        longest_segment("sector")


turns = st.floats(-50.0, 50.0)


@given(ws=sectors, turn=turns)
def test_turning_the_joint_range_turns_the_segment_and_keeps_its_length(ws, turn):
    if ws.full_turn:
        return
    seg = longest_segment(ws)
    rot = longest_segment(AnnularSector(ws.r_min, ws.r_max, ws.phi_min + turn, ws.phi_max + turn))
    assert rot.length == pytest.approx(seg.length, rel=1e-12)
    assert rot.family == seg.family
    c, s = np.cos(turn), np.sin(turn)
    R = np.array([[c, -s], [s, c]])
    scale = 1e-9 * ws.r_max * (1 + abs(turn))
    assert np.allclose(rot.A, R @ seg.A, atol=scale) and np.allclose(rot.B, R @ seg.B, atol=scale)


@given(ws=sectors)
def test_mirroring_the_joint_range_mirrors_the_segment(ws):
    if ws.full_turn:
        return
    seg = longest_segment(ws)
    mir = longest_segment(AnnularSector(ws.r_min, ws.r_max, -ws.phi_max, -ws.phi_min))
    assert mir.length == seg.length  # the same width and radii: the same arithmetic
    # its mirror image is a longest segment of the original sector (the same one, unless two tie)
    flip = np.array([1.0, -1.0])
    A, B = flip * mir.A, flip * mir.B
    lam = np.linspace(0, 1, 2001)
    assert inside(ws, A + lam[:, None] * (B - A), tol=1e-7 * ws.r_max).all()
    if seg.family == "tangent chord" or (seg.ends[0].startswith("outer") and seg.ends[1].startswith("outer")):
        assert np.allclose([B, A], [seg.A, seg.B], atol=1e-12 * ws.r_max)  # unique: the mirror swaps A and B


@pytest.mark.parametrize("r_min", [1e-13, 1e-50, 1e-100])
def test_a_tiny_inner_radius_keeps_the_tangent_point_exact(r_min):
    ws = AnnularSector(r_min, 1.0, 0.0, np.radians(200.0))
    seg = longest_segment(ws)
    assert seg.family == "tangent chord" and seg.line.h == r_min  # the distance is the datum itself
    assert np.hypot(*seg.touch) == pytest.approx(r_min, rel=1e-15)


def test_exact_endpoints_from_exact_data():
    import sympy as sp

    seg = longest_segment(AnnularSector(0.6, 1.0, 0.0, 2 * np.pi))
    (rA, fA), (_, fB) = seg.exact_polar(sp.Rational(3, 5), 1, 0, 2 * sp.pi)
    assert rA == 1 and sp.simplify(sp.cos(fB - fA) - (2 * sp.Rational(3, 5) ** 2 - 1)) == 0
    assert float(sp.sqrt(2 - 2 * sp.cos(fB - fA))) == pytest.approx(seg.length, rel=1e-14)


def test_polar_line_of_two_points():
    ln = polar_line(1.0, 0.0, 1.0, 2 * np.pi / 3)
    assert ln.h == pytest.approx(0.5, rel=1e-15) and ln.sigma == 1
    assert ln.x_A == pytest.approx(-np.sqrt(3) / 2) and ln.L == pytest.approx(np.sqrt(3))
    back = polar_line(1.0, 2 * np.pi / 3, 1.0, 0.0)
    assert back.sigma == -1 and back.h == pytest.approx(ln.h)
    with pytest.raises(InvalidParameterError, match="phi_B"):
        polar_line(1.0, 0.0, 1.0, np.pi)


def segment_distance_from_base(A, B):
    """The distance of the segment A-B from the origin, in 50-digit arithmetic from the floats A, B."""
    mpmath.mp.dps = 50
    a, b = [mpmath.mpf(float(x)) for x in A], [mpmath.mpf(float(x)) for x in B]
    d = [b[0] - a[0], b[1] - a[1]]
    t = min(max(-(a[0] * d[0] + a[1] * d[1]) / (d[0] ** 2 + d[1] ** 2), 0), 1)
    return mpmath.hypot(a[0] + t * d[0], a[1] + t * d[1])


THIN = [
    (0.999999999999, 1.0, 0.0046),  # the outer chord of this thin ring would leave it (28 times too long)
    (2.9999999999999996, 3.0, 360.0),  # the thinnest ring of floats: 1 - r/R rounds to 3/4 of its value
    (0.996194698191365, 1.0, 10.0),  # the outer chord would enter the hole by 1e-10 m (a ring 3.8e-3 m thick)
    (1e-20, 1.0, 180.0),  # half a turn about a tiny hole: the outer chord would be a diameter through it
]


@pytest.mark.parametrize("r, R, w_deg", THIN)
def test_a_thin_ring_or_a_half_turn_holds_only_its_tangent_chord(r, R, w_deg):
    seg = longest_segment(AnnularSector(r, R, 0.0, 2 * np.pi if w_deg == 360 else np.radians(w_deg)))
    mpmath.mp.dps = 50
    exact = 2 * mpmath.sqrt((mpmath.mpf(R) - r) * (mpmath.mpf(R) + r))  # the chord tangent to the inner circle
    assert seg.family == "tangent chord"
    assert seg.length == pytest.approx(float(exact), rel=EXACT_REL, abs=0)
    # it stays in the ring: it enters the hole by a fraction of the ring's thickness at most (the tie), and
    # by the rounding of its ends' coordinates
    ulp = 4 * np.finfo(float).eps * R
    depth = float(r - segment_distance_from_base(seg.A, seg.B))
    assert depth <= 2 * TIE_REL * (R - r) + ulp, f"enters the hole by {depth:.3g} m"
    assert max(np.hypot(*seg.A), np.hypot(*seg.B)) <= R + ulp
