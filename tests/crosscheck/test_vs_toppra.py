"""The velocity-limited minimum time against TOPP-RA (toppra) with only joint velocity constraints.

Conventions met: TOPP-RA discretises the path on a grid and parametrises ``x = sdot^2``; with no
acceleration constraint it still needs boundary speeds. Since the exercise lets velocities jump, we start
and end TOPP-RA at our ``sdot_max(0)`` and ``sdot_max(L)`` (starting at rest would add a spurious
acceleration interval on the first grid cell). Its duration converges to ours as the grid is refined.
"""

import numpy as np
import pytest
import sympy as sp

ta = pytest.importorskip("toppra")
import toppra.algorithm as algo  # noqa: E402
import toppra.constraint as constraint  # noqa: E402

from robotics_i.exercises import solve_ex2  # noqa: E402
from robotics_i.timing import JointPath, min_time_velocity_limited  # noqa: E402


def toppra_time(path: JointPath, V, sd0, sd1, n=2000):
    ss = np.linspace(path.lo, path.hi, n + 1)
    spline = ta.SplineInterpolator(ss, path.q_of(ss))
    vel = constraint.JointVelocityConstraint(np.vstack([-np.asarray(V), np.asarray(V)]).T)
    instance = algo.TOPPRA([vel], spline, gridpoints=ss, parametrizer="ParametrizeConstAccel")
    traj = instance.compute_trajectory(sd0, sd1)
    assert traj is not None, "TOPP-RA found no parametrisation"
    return traj.duration


def test_exam_path_time_matches_toppra_and_the_exact_3s():
    res = solve_ex2(closed_form=False)  # the closed-form timing of the RP line
    tm = res.timing
    T_ta = toppra_time(res.path, tm.V, float(tm.sdot_max(res.path.lo)), float(tm.sdot_max(res.path.hi)))
    assert tm.T == pytest.approx(3.0, abs=1e-12)
    assert T_ta == pytest.approx(3.0, rel=2e-3)
    assert abs(tm.T - 3.0) < abs(T_ta - 3.0)


@pytest.mark.parametrize("seed", range(8))
def test_random_paths_and_limits_match_toppra(seed):
    rng = np.random.default_rng(seed)
    s = sp.Symbol("s")
    c = rng.uniform(-1, 1, size=(2, 3))
    q = sp.ImmutableMatrix([c[i, 0] * s + 0.6 * sp.sin(2 + 3 * c[i, 2] * s + i) for i in range(2)])
    path = JointPath(s, q, 1.0 + rng.uniform())
    V = rng.uniform(0.2, 2.0, size=2)
    ours = min_time_velocity_limited(path, V)
    T_ta = toppra_time(path, V, float(ours.sdot_max(0.0)), float(ours.sdot_max(path.L)))
    assert T_ta == pytest.approx(ours.T, rel=3e-3)


def test_a_path_where_the_saturated_joint_changes_matches_toppra():
    s = sp.Symbol("s")
    path = JointPath(s, sp.ImmutableMatrix([s, s**2]), 1.0)
    ours = min_time_velocity_limited(path, [1.0, 1.0])
    assert ours.saturated == (0, 1)
    T_ta = toppra_time(path, [1.0, 1.0], float(ours.sdot_max(0.0)), float(ours.sdot_max(1.0)))
    assert T_ta == pytest.approx(ours.T, rel=1e-3)
    assert ours.T == pytest.approx(1.25, abs=1e-12)  # exact: 1/2 + (1 - 1/4)
