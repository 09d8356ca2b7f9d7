"""The simulated closed loop of exercise 3 against python-control's own responses of the error dynamics.

Conventions met: ``control.initial_response`` returns outputs with shape (outputs, time); our runs are
(time, axes). The discrete model ``I - Tc K`` is the *first-order* model of the sampled loop: the
nonlinear sampled loop also carries the error of holding the feedforward over a sample and of the arm's
curvature, so it matches to a tolerance of order ``Tc`` rather than to rounding.
"""

import numpy as np
import pytest

ct = pytest.importorskip("control")

from robotics_i.control import error_system, simulate, simulate_discrete  # noqa: E402
from robotics_i.exam import Ex3Data  # noqa: E402
from robotics_i.exercises import solve_ex3  # noqa: E402


@pytest.mark.parametrize("theta0", [(-np.pi / 2, 0.0, np.pi / 6), (-np.pi / 2 + 0.1, 0.05, np.pi / 6 - 0.1)])
def test_continuous_closed_loop_matches_initial_response(theta0):
    res = solve_ex3(Ex3Data(theta0=theta0), n_samples=301)
    K = np.array([1.3, res.K[1], 3.7])
    run = simulate(res.arm, res.traj, K, res.q0, n_samples=301)
    resp = ct.initial_response(error_system(K), T=run.t, X0=res.e0)
    assert np.abs(resp.outputs.T - run.e).max() < 1e-8


def test_sampled_closed_loop_matches_the_discrete_model():
    res = solve_ex3(n_samples=101)
    Tc = 1e-3
    run = simulate_discrete(res.arm, res.traj, res.K, res.q0, Tc=Tc)
    resp = ct.initial_response(error_system(res.K, Tc), T=run.t, X0=res.e0)
    err = np.abs(resp.outputs.T - run.e).max()
    assert err < 2e-3 * np.linalg.norm(res.e0)  # O(Tc) effects only
    # and the python-control discrete model decays like (1 - Tc k)^n exactly
    n = np.arange(run.t.size)
    assert np.allclose(resp.outputs[1], res.e0[1] * (1 - Tc * res.K[1]) ** n, rtol=1e-10, atol=1e-15)
