"""Kinematics and the trapezoid against Peter Corke's Robotics Toolbox for Python (roboticstoolbox-python).

Conventions met:

* ``DHRobot`` with ``RevoluteDH`` is the *standard* DH convention, as ours (``Rz(theta) Tz(d) Tx(a) Rx(alpha)``);
  ``RevoluteMDH`` (modified DH) would not match.
* ``jacob0`` is the 6 x n geometric Jacobian in the base frame with the *translational* rows first
  (``v`` then ``omega``); our analytic position Jacobian ``df/dq`` equals its first three rows.
* The planar 2R arm of exercise 1 is a DH chain with ``alpha = 0``; our model keeps x and y only.
* ``trapezoidal_func(q0, qf, T, V)`` is defined by the motion time ``T`` and the cruise speed ``V`` (the
  acceleration follows as ``V / tb``); ours by ``v_max`` and ``a_max``. Given our ``T`` and ``V = v_max``
  it must produce our blend time and our acceleration. At the instants where the acceleration jumps the
  two pick different sides (at ``t = T`` the Toolbox reports the deceleration, we report rest).
"""

import numpy as np
import pytest

rtb = pytest.importorskip("roboticstoolbox")

from robotics_i.kinematics import anthropomorphic_arm, planar_2r_arm  # noqa: E402
from robotics_i.timing import TrapezoidalProfile  # noqa: E402


def rtb_anthropomorphic(a2, a3, d1=0.0):
    return rtb.DHRobot([rtb.RevoluteDH(alpha=np.pi / 2, d=d1), rtb.RevoluteDH(a=a2), rtb.RevoluteDH(a=a3)], name="3R")


def test_anthropomorphic_fk_and_jacobian_match_rtb_on_random_configurations():
    rng = np.random.default_rng(42)
    for a2, a3, d1 in ((1.5, 1.0, 0.0), (0.7, 1.3, 0.4)):
        ours = anthropomorphic_arm(a2, a3, d1)
        theirs = rtb_anthropomorphic(a2, a3, d1)
        Q = rng.uniform(-np.pi, np.pi, size=(300, 3))
        P, J = ours.p(Q), ours.J(Q)
        for q, p, j in zip(Q, P, J, strict=True):
            assert np.allclose(theirs.fkine(q).t, p, atol=1e-12)
            assert np.allclose(theirs.jacob0(q)[:3], j, atol=1e-12)


def test_planar_2r_matches_rtb():
    ours = planar_2r_arm(0.1492, 0.1905)
    theirs = rtb.DHRobot([rtb.RevoluteDH(a=0.1492), rtb.RevoluteDH(a=0.1905)])
    rng = np.random.default_rng(7)
    for q in rng.uniform(-np.pi, np.pi, size=(300, 2)):
        assert np.allclose(theirs.fkine(q).t[:2], ours.p(q), atol=1e-14)
        assert np.allclose(theirs.jacob0(q)[:2], ours.J(q), atol=1e-14)


@pytest.mark.parametrize("L, v, a", [(np.sqrt(5), 0.5, 5.0), (3.0, 1.0, 2.0), (0.7, 0.4, 1.1)])
def test_trapezoid_matches_rtb_trapezoidal_func(L, v, a):
    ours = TrapezoidalProfile(L, v, a)
    assert ours.kind == "trapezoidal"
    theirs = rtb.trapezoidal_func(0.0, L, ours.T, V=v)
    assert theirs.tb == pytest.approx(ours.T_s, rel=1e-12)
    t = np.linspace(0, ours.T, 2001)
    s, sd, sdd = theirs(t)
    assert np.allclose(s, ours.s(t), atol=1e-12)
    assert np.allclose(sd, ours.sdot(t), atol=1e-12)
    assert np.max(sd) == pytest.approx(ours.v_peak, rel=1e-12)
    # the acceleration jumps at 0, T_s, T - T_s and T; at those instants the two libraries pick different sides
    # (at t = T the Toolbox still reports the deceleration, we report rest), so compare between them
    jumps = np.array([0.0, ours.T_s, ours.T - ours.T_s, ours.T])
    inner = np.min(np.abs(t[:, None] - jumps), axis=1) > 1e-9
    assert np.allclose(sdd[inner], ours.sddot(t[inner]), atol=1e-9)


def test_rtb_trapezoidal_trajectory_has_our_duration_blend_and_peak():
    prof = TrapezoidalProfile(np.sqrt(5), 0.5, 5.0)
    traj = rtb.trapezoidal(0.0, prof.L, np.linspace(0, prof.T, 4001), V=prof.v_max)
    assert traj.q[-1] == pytest.approx(prof.L, rel=1e-12)
    assert np.max(traj.qd) == pytest.approx(prof.v_peak, rel=1e-12)
    assert np.max(np.abs(traj.qdd)) == pytest.approx(prof.a_max, rel=1e-9)
