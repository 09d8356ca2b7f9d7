"""Timing laws: trapezoid, velocity-limited minimum time, the RP closed forms."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from robotics_i._validate import InvalidParameterError
from robotics_i.exam import Ex2Data
from robotics_i.exercises import rp_line_path, solve_ex2
from robotics_i.timing import (
    JointPath,
    TrapezoidalProfile,
    min_time_velocity_limited,
    rp_saturated_closed_form,
)

pos = st.floats(0.01, 10.0)


@given(L=pos, v=pos, a=pos)
def test_trapezoid_is_continuous_reaches_L_and_respects_bounds(L, v, a):
    prof = TrapezoidalProfile(L, v, a)
    t = np.linspace(-0.1, prof.T + 0.1, 4001)
    s, sd, sdd = prof.s(t), prof.sdot(t), prof.sddot(t)
    assert prof.s(prof.T) == pytest.approx(L, rel=1e-12)
    assert prof.s(0.0) == 0.0 and prof.sdot(0.0) == 0.0 and prof.sdot(prof.T) == pytest.approx(0.0, abs=1e-12)
    assert np.all(sd <= v * (1 + 1e-12)) and np.all(np.abs(sdd) <= a)
    assert np.max(np.abs(np.diff(s))) <= v * (t[1] - t[0]) * (1 + 1e-9)  # s continuous, slope <= v
    assert np.max(np.abs(np.diff(sd))) <= a * (t[1] - t[0]) * (1 + 1e-9)  # sdot continuous, slope <= a
    # sdot is the derivative of s
    mid = 0.5 * (t[1:] + t[:-1])
    assert np.allclose(np.diff(s) / np.diff(t), prof.sdot(mid), atol=a * (t[1] - t[0]))
    if prof.kind == "trapezoidal":
        assert L > v**2 / a and prof.v_peak == v and prof.T == pytest.approx(L / v + v / a)
    else:
        assert L <= v**2 / a and prof.v_peak == pytest.approx(np.sqrt(L * a)) and prof.T == pytest.approx(2 * prof.T_s)


def test_trapezoid_exam_piecewise_law():
    prof = TrapezoidalProfile(np.sqrt(5), 0.5, 5.0)
    T = prof.T
    for t in (0.03, 0.07):
        assert prof.s(t) == pytest.approx(2.5 * t**2)
    for t in (0.5, 2.0, T - 0.2):
        assert prof.s(t) == pytest.approx(0.5 * (t - 0.05))
    for t in (T - 0.08, T - 0.01):
        assert prof.s(t) == pytest.approx(-2.5 * (t - T) ** 2 + 0.5 * (T - 0.1))


def random_path(seed):
    s = sp.Symbol("s")
    rng = np.random.default_rng(seed)
    c = rng.uniform(-1, 1, size=(2, 3))
    q = sp.ImmutableMatrix([c[i, 0] * s + c[i, 1] * sp.sin(3 * c[i, 2] * s + i) for i in range(2)])
    return JointPath(s, q, 1.0 + rng.uniform())


@given(seed=st.integers(0, 10_000), V=st.tuples(st.floats(0.1, 3), st.floats(0.1, 3)))
def test_velocity_limited_timing_is_feasible_reaches_the_goal_and_is_fastest(seed, V):
    path = random_path(seed)
    res = min_time_velocity_limited(path, V)
    t = np.linspace(0, res.T, 3001)
    m = res.sample(t)
    assert np.all(np.abs(m.qdot) <= np.array(V) * (1 + 1e-9)), "a velocity limit is exceeded"
    assert m.s[0] == 0.0 and m.s[-1] == pytest.approx(path.L, abs=1e-9)
    assert np.all(np.diff(m.s) >= -1e-12)
    # at every instant one joint is at its limit (the speed cannot be raised)
    assert np.allclose(np.max(np.abs(m.qdot) / V, axis=1), 1.0, atol=1e-9)
    # any other feasible timing, sdot(s) = c(s) sdot_max(s) with 0 < c <= 1, is no faster
    s = np.linspace(0, path.L, 20001)
    c = 0.6 + 0.4 * np.abs(np.sin(7 * s + seed))
    slower = np.trapezoid(1 / (c * res.sdot_max(s)), s)
    assert slower >= res.T * (1 - 1e-4)
    # the quadrature T agrees with a dense trapezoid rule
    assert np.trapezoid(1 / res.sdot_max(s), s) == pytest.approx(res.T, rel=1e-6)


def test_limiting_joint_changes_along_the_path():
    s = sp.Symbol("s")
    path = JointPath(s, sp.ImmutableMatrix([s, s**2]), 1.0)  # dq/ds = (1, 2s): joint 2 limits for s > 1/2
    res = min_time_velocity_limited(path, [1.0, 1.0])
    assert res.saturated == (0, 1)
    assert res.breaks == pytest.approx([0.0, 0.5, 1.0])
    assert res.saturated_fraction == pytest.approx([0.5, 0.5])
    assert res.T == pytest.approx(0.5 + (1.0 - 0.25), abs=1e-12)  # int_0^.5 1 ds + int_.5^1 2s ds


def test_exam_path_with_a_tighter_second_limit_makes_joint_2_active():
    res = solve_ex2(Ex2Data(V=(np.radians(40), 0.5)), closed_form=False)
    frac = res.timing.saturated_fraction
    assert 0 < frac[1] < 1 and frac.sum() == pytest.approx(1.0)
    assert res.timing.T > 3.0 and res.max_abs_qdot[1] == pytest.approx(0.5, rel=1e-9)


def test_rp_closed_form_agrees_with_the_numeric_timing():
    res = solve_ex2()
    assert res.closed_form is not None and res.closed_form_deviation < 1e-8
    # a different segment, joint 1 still saturated
    A, B = np.array([1.2, 0.3]), np.array([-0.4, 1.1])
    path = rp_line_path(A, B, float(np.arctan2(A[1], A[0])))
    num = min_time_velocity_limited(path, [0.5, 10.0])
    assert set(num.saturated) == {0} and num.saturated_fraction[0] == 1.0
    cf = rp_saturated_closed_form(A, B, 0.5)
    assert float(cf.T) == pytest.approx(num.T, rel=1e-10)
    t = np.linspace(0, num.T, 50)
    ana, m = cf.evaluate(t), num.sample(t)
    assert np.allclose(ana["q2"], m.q[:, 1], atol=1e-8) and np.allclose(ana["sdot"], m.sdot, atol=1e-7)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: TrapezoidalProfile(0, 1, 1), "L"),
        (lambda: TrapezoidalProfile(1, -1, 1), "v_max"),
        (lambda: TrapezoidalProfile(1, 1, "a"), "a_max"),
        (lambda: TrapezoidalProfile(1, 1, 1).s([np.nan]), "t"),
        (lambda: min_time_velocity_limited(random_path(0), [1.0, 0.0]), "V"),
        (lambda: min_time_velocity_limited(random_path(0), [1.0]), "V"),
        (lambda: min_time_velocity_limited("path", [1.0, 1.0]), "path"),
        (lambda: min_time_velocity_limited(random_path(0), [1.0, 1.0], n_grid=3), "n_grid"),
        (lambda: min_time_velocity_limited(random_path(0), [1.0, 1.0]).sample([-1.0]), "t"),
        (lambda: JointPath(sp.Symbol("s"), sp.ImmutableMatrix([1]), -1.0), "L"),
        (lambda: rp_saturated_closed_form([1, 0], [1, 0], 1.0), "B"),
        (lambda: rp_saturated_closed_form([1, 0], [2, 0], 1.0), "A, B"),
        (lambda: rp_saturated_closed_form([1, 0], [0, 1], 0.0), "V1"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(InvalidParameterError) as info:
        call()
    assert info.value.parameter == name


def test_joint_path_is_continuous_where_the_segment_crosses_the_angle_pi():
    res = solve_ex2(Ex2Data((np.radians(100), np.radians(260)), (0.5, 1.0), (np.radians(40), 1.5)), closed_form=False)
    m = res.timing.sample(np.linspace(0, res.timing.T, 2001))
    assert np.all(np.abs(np.diff(m.q[:, 0])) < 1e-2)  # no 2 pi jump
    lo, hi = res.workspace.phi_min, res.workspace.phi_max
    assert np.all((m.q[:, 0] >= lo - 1e-9) & (m.q[:, 0] <= hi + 1e-9))
    assert np.allclose(res.arm.p(m.q[[0, -1]]), [res.segment.A, res.segment.B], atol=1e-9)
