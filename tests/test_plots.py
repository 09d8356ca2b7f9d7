"""Figures and animations: each answers for its exercise, has labelled axes, and rejects the wrong input."""

import matplotlib

matplotlib.use("Agg")

import pytest
from matplotlib import pyplot as plt

from robotics_i import plots
from robotics_i._validate import InvalidParameterError
from robotics_i.animate import arm3d_animation, rp_animation, to_html
from robotics_i.control import simulate_discrete
from robotics_i.exercises import solve_ex1, solve_ex2, solve_ex3


@pytest.fixture(scope="module")
def results():
    return solve_ex1(), solve_ex2(closed_form=False), solve_ex3(n_samples=201)


FIGURES = {
    0: ["uncertainty_figure", "linearisation_figure"],
    1: ["workspace_figure", "executed_path_figure", "path_timing_figure", "joint_motion_figure",
        "speed_limits_figure"],
    2: ["arm3d_figure", "error_components_figure", "error_norm_figure", "singularity_figure"],
}  # fmt: skip


@pytest.mark.parametrize("index, name", [(i, n) for i, names in FIGURES.items() for n in names])
def test_figure_has_labelled_axes_and_rejects_another_exercise(results, index, name):
    fn = getattr(plots, name)
    fig = fn(results[index])
    try:
        assert all(ax.get_ylabel() or ax.get_xlabel() for ax in fig.axes), f"{name}: an axes without labels"
        assert any(ax.get_xlabel() for ax in fig.axes), f"{name}: no x label"
    finally:
        plt.close(fig)
    with pytest.raises(InvalidParameterError, match="res: must be an"):
        fn(results[(index + 1) % 3])


def test_discrete_figure_and_redraw_into_an_existing_figure(results):
    res = results[2]
    run_d = simulate_discrete(res.arm, res.traj, res.K, res.q0, Tc=0.01)
    plt.close(plots.discrete_vs_continuous_figure(res, run_d))
    fig = plots.uncertainty_figure(results[0])
    again = plots.uncertainty_figure(results[0], fig=fig)
    assert again is fig and len(fig.axes) == 2
    plt.close(fig)


def test_linearisation_figure_checks_its_scales(results):
    with pytest.raises(InvalidParameterError, match="scales"):
        plots.linearisation_figure(results[0], scales=[1.0, -2.0])


def test_animations_are_self_contained_html(results):
    before = len(plt.get_fignums())
    html = to_html(rp_animation(results[1], frames=4))
    assert len(plt.get_fignums()) == before  # to_html closes the animation's figure
    assert html.count("data:image/png;base64,") == 4 or "frames[3]" in html
    assert "font-awesome" not in html and "https://" not in html and "Next frame" in html
    html3 = to_html(arm3d_animation(results[2], frames=3))
    assert "frames[2]" in html3 and "https://" not in html3
