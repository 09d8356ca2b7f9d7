"""Encoder resolution and the worst-case Cartesian error."""

import itertools
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from robotics_i._validate import InvalidParameterError
from robotics_i.kinematics import anthropomorphic_arm, planar_2r_arm
from robotics_i.tolerances import EXACT_REL
from robotics_i.uncertainty import encoder_resolution, image_polygon, worst_case_error

angle = st.floats(-np.pi, np.pi)


def test_resolution_is_one_pulse_and_quadrature_divides_it():
    assert encoder_resolution([8192, 4096]) == pytest.approx([2 * np.pi / 8192, 2 * np.pi / 4096], rel=1e-15)
    assert encoder_resolution([1000], quadrature=4) == pytest.approx([2 * np.pi / 4000])
    assert encoder_resolution(360, quadrature=2) == pytest.approx([np.pi / 360])


@given(l1=st.floats(0.1, 1), l2=st.floats(0.1, 1), q=st.tuples(angle, angle), seed=st.integers(0, 2**32 - 1))
def test_vertex_worst_case_is_never_exceeded_inside_the_box(l1, l2, q, seed):
    arm = planar_2r_arm(l1, l2)
    r = encoder_resolution([8192, 4096])
    res = worst_case_error(arm, q, r)
    dq = np.random.default_rng(seed).uniform(-1, 1, size=(2000, 2)) * r
    norms = np.linalg.norm(dq @ res.J.T, axis=1)
    assert norms.max() <= res.max_norm * (1 + 1e-12)
    # and the maximum is attained: it is the norm of a vertex image
    assert res.max_norm == pytest.approx(max(c.norm for c in res.corners))


def test_worst_case_is_exact_against_a_fine_boundary_scan():
    arm = anthropomorphic_arm(1.5, 1.0)
    r = np.array([1e-3, 2e-3, 5e-4])
    res = worst_case_error(arm, [0.3, -0.4, 1.1], r)
    # a convex function on a box: the max over a dense grid on the faces cannot exceed the vertex max
    g = np.linspace(-1, 1, 21)
    pts = np.array(list(itertools.product(g, g, g))) * r
    assert np.linalg.norm(pts @ res.J.T, axis=1).max() == pytest.approx(res.max_norm, rel=1e-12)


def test_corner_structure_and_nonlinear_check():
    res = worst_case_error(planar_2r_arm(0.1492, 0.1905), np.radians([45, -60]), encoder_resolution([8192, 4096]))
    assert len(res.corners) == 4
    by_signs = {c.signs: c for c in res.corners}
    assert np.allclose(by_signs[(1, 1)].dp, -by_signs[(-1, -1)].dp)
    assert np.allclose(by_signs[(1, -1)].dp, -by_signs[(-1, 1)].dp)
    # second-order terms are ~ |dq|^2 * link length, far below the first-order error
    for c in res.corners:
        assert np.linalg.norm(c.dp_nonlinear - c.dp) < 1e-6
    assert res.max_norm_nonlinear == pytest.approx(res.max_norm, rel=1e-2)


@pytest.mark.parametrize("J", [[[-0.0562, 0.0493], [0.2895, 0.1840]], [[0.2895, 0.1840], [-0.0562, 0.0493]],
                               [[1.0, 2.0, -1.0], [0.5, -1.0, 2.0]]])  # fmt: skip
def test_image_polygon_is_the_convex_image_counter_clockwise(J):
    J = np.array(J)
    r = np.array([2e-3, 3e-3, 1e-3])[: J.shape[1]]
    poly = image_polygon(J, r)
    x, y = poly[:, 0], poly[:, 1]
    area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    corners = np.array(list(itertools.product((1, -1), repeat=J.shape[1]))) * r @ J.T
    if J.shape[1] == 2:
        assert poly.shape == (4, 2)
        assert area == pytest.approx(abs(np.linalg.det(J)) * 4 * r[0] * r[1])  # counter-clockwise: positive
    # convex, counter-clockwise, and every image of a corner inside it
    edges = np.roll(poly, -1, axis=0) - poly
    assert np.all(edges[:, 0] * np.roll(edges[:, 1], -1) - edges[:, 1] * np.roll(edges[:, 0], -1) > 0)
    for c in corners:
        assert np.all(edges[:, 0] * (c[1] - poly[:, 1]) - edges[:, 1] * (c[0] - poly[:, 0]) >= -1e-15)


def test_nonlinear_worst_case_is_taken_over_every_corner():
    # a box so large that the exact displacement is largest at another corner than the linear one
    arm = planar_2r_arm(1.0, 1.0)
    q, r = np.array([0.074, 2.83]), np.array([0.081, 0.475])
    res = worst_case_error(arm, q, r)
    exact = [np.linalg.norm(arm.p(q + np.array(s) * r) - arm.p(q)) for s in itertools.product((1, -1), repeat=2)]
    assert res.max_norm_nonlinear == pytest.approx(max(exact), rel=1e-12)
    assert res.worst.norm_nonlinear < max(exact) * (1 - 1e-3)  # the linear worst corner is not the exact one


@pytest.mark.parametrize("pulses", [[2**20, 2**20], [2**40, 2**30], [2**53, 2**53]])
def test_nonlinear_displacement_keeps_full_precision_for_fine_encoders(pulses):
    import mpmath

    arm = planar_2r_arm(0.1492, 0.1905)
    q = np.radians([45.0, -60.0])
    res = worst_case_error(arm, q, encoder_resolution(pulses))
    mpmath.mp.dps = 60
    l1, l2 = (mpmath.mpf(x) for x in arm.values)
    for c in res.corners:
        q1, q2, d1, d2 = (mpmath.mpf(float(x)) for x in (*q, *c.dq))
        dx = l1 * (mpmath.cos(q1 + d1) - mpmath.cos(q1)) + l2 * (mpmath.cos(q1 + q2 + d1 + d2) - mpmath.cos(q1 + q2))
        dy = l1 * (mpmath.sin(q1 + d1) - mpmath.sin(q1)) + l2 * (mpmath.sin(q1 + q2 + d1 + d2) - mpmath.sin(q1 + q2))
        assert c.dp_nonlinear == pytest.approx([float(dx), float(dy)], rel=1e-12, abs=1e-30)


def exact_2r(length, theta_deg, pulses, dps=60):
    """The worst case of the planar 2R arm, linear and nonlinear, at angles given in degrees, in 60 digits."""
    import mpmath

    mpmath.mp.dps = dps
    l1 = l2 = mpmath.mpf(length)
    t1, t2 = (mpmath.mpf(x) * mpmath.pi / 180 for x in theta_deg)
    r = [2 * mpmath.pi / n for n in pulses]

    def f(a, b):
        return [l1 * mpmath.cos(a) + l2 * mpmath.cos(a + b), l1 * mpmath.sin(a) + l2 * mpmath.sin(a + b)]

    J = [[-l1 * mpmath.sin(t1) - l2 * mpmath.sin(t1 + t2), -l2 * mpmath.sin(t1 + t2)],
         [l1 * mpmath.cos(t1) + l2 * mpmath.cos(t1 + t2), l2 * mpmath.cos(t1 + t2)]]  # fmt: skip
    lin, nonlin = [], []
    for s in itertools.product((1, -1), repeat=2):
        d = [s[0] * r[0], s[1] * r[1]]
        lin.append(mpmath.hypot(J[0][0] * d[0] + J[0][1] * d[1], J[1][0] * d[0] + J[1][1] * d[1]))
        moved, here = f(t1 + d[0], t2 + d[1]), f(t1, t2)
        nonlin.append(mpmath.hypot(moved[0] - here[0], moved[1] - here[1]))
    return float(max(lin)), float(max(nonlin))


FOLDED = [  # (length, theta in deg, pulses): the elbow folded back on equal links, where J's first column vanishes
    (1.0, (0, 180), (1, 2**53)),  # a first encoder of one pulse a turn: that column is multiplied by 2 pi
    (1.0, (90, 180), (4, 2**40)),
    (0.5, (45, -180), (1, 2**53)),
    (2.0, (-30, 180), (2, 2**30)),
    (1.0, (0, 90), (1, 2**53)),  # not folded: the quarter turns are exact too
]


@pytest.mark.parametrize(
    "to_rad", [np.radians, lambda x: [math.radians(a) for a in x], lambda x: np.array(x) * np.pi / 180]
)
@pytest.mark.parametrize("length, theta_deg, pulses", FOLDED)
def test_a_folded_elbow_of_equal_links_is_exact(length, theta_deg, pulses, to_rad):
    res = worst_case_error(planar_2r_arm(length, length), to_rad(theta_deg), encoder_resolution(pulses))
    lin, nonlin = exact_2r(length, theta_deg, pulses)
    assert res.max_norm == pytest.approx(lin, rel=EXACT_REL, abs=0)  # was 49 % high at (0, 180)
    assert res.max_norm_nonlinear == pytest.approx(nonlin, rel=EXACT_REL, abs=0)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: encoder_resolution([0, 4096]), "pulses[0]"),
        (lambda: encoder_resolution([8192, 40.5]), "pulses[1]"),
        (lambda: encoder_resolution([10**400, 4096]), "pulses[0]"),
        (lambda: encoder_resolution([2**53 + 1, 4096]), "pulses[0]"),
        (lambda: encoder_resolution([8192], quadrature=3), "quadrature"),
        (lambda: encoder_resolution([[1, 2]]), "pulses"),
        (lambda: worst_case_error(planar_2r_arm(1, 1), [0.0], [1e-3, 1e-3]), "q_hat"),
        (lambda: worst_case_error(planar_2r_arm(1, 1), [0.0, 0.0], [1e-3, -1e-3]), "resolution"),
        (lambda: image_polygon(np.eye(3), [1, 1, 1]), "J"),
        (lambda: image_polygon(np.eye(2), [1]), "resolution"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(InvalidParameterError) as info:
        call()
    assert info.value.parameter == name
