"""Interactive "what if" explorers for the notebooks (ipywidgets).

Each explorer shows controls for the data of one exercise, solves it again with the package's solvers
whenever a control changes, and redraws its figure and a one-line summary. Use it in Jupyter::

    from robotics_i.explore import Ex2Explorer
    Ex2Explorer()            # the last expression of a cell displays the controls

The computation is :meth:`compute` (a pure function of the control values, also used by the book's
static tables of precomputed cases); :meth:`update` is the callback the controls call. ipywidgets is
imported when an explorer is created.
"""

from __future__ import annotations

import html
import math
from collections.abc import Callable
from typing import Any

import numpy as np
from matplotlib import pyplot as plt

from .exam import EX1, EX2, EX3, Ex1Data, Ex2Data, Ex3Data
from .exercises import Ex1Result, Ex2Result, Ex3Result, solve_ex1, solve_ex2, solve_ex3
from .plots import STYLE, error_norm_axes, speed_limits_figure, uncertainty_figure, workspace_figure
from .quantities import TABLES

__all__ = ["Ex1Explorer", "Ex2Explorer", "Ex3Explorer", "summary"]

DEG = math.pi / 180.0
PULSES = (256, 512, 1024, 2048, 4096, 8192, 16384, 32768, 65536)


class _Explorer:
    """Controls + summary + figure; subclasses define the controls, :meth:`compute`, :meth:`draw`, :meth:`describe`."""

    size = (9.0, 4.0)

    def __init__(self) -> None:
        import ipywidgets as w

        self.controls: dict[str, Any] = self._controls(w)
        self.summary = w.HTML()
        self.output = w.Output()
        with plt.ioff(), plt.rc_context(STYLE):
            self.figure = plt.figure(figsize=self.size, layout="constrained")
        for c in self.controls.values():
            c.observe(lambda _change: self.update(), names="value")
        rows = list(self.controls.values())
        self.widget = w.VBox([w.HBox(rows[: (len(rows) + 1) // 2]), w.HBox(rows[(len(rows) + 1) // 2 :]),
                              self.summary, self.output])  # fmt: skip
        self.result: Any = None
        self.update()

    def _controls(self, w: Any) -> dict[str, Any]:  # pragma: no cover - abstract
        raise NotImplementedError

    def values(self) -> dict[str, Any]:
        """The current value of every control."""
        return {k: c.value for k, c in self.controls.items()}

    def update(self) -> None:
        """Solve with the current values, then redraw the figure and the summary."""
        from IPython import get_ipython
        from IPython.display import clear_output, display

        try:
            self.result = self.compute(**self.values())
        except ValueError as exc:  # a combination of values with no answer: say so, keep the last figure
            self.summary.value = f"<b>no solution:</b> {exc}"
            return
        with plt.rc_context(STYLE):
            self.draw(self.result)
        self.summary.value = self.describe(self.result)
        if getattr(get_ipython(), "kernel", None) is not None:  # a notebook: show the new figure in place
            with self.output:
                clear_output(wait=True)
                display(self.figure)

    #: A pure function of the control values (a static method of each explorer) that solves the exercise.
    compute: Callable[..., Any]

    def draw(self, result: Any) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    def describe(self, result: Any) -> str:  # pragma: no cover - abstract
        raise NotImplementedError

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)


class Ex1Explorer(_Explorer):
    """Exercise 1: encoder counts, nominal configuration and quadrature -> worst-case error.

    Examples
    --------
    >>> ex = Ex1Explorer()
    >>> ex.controls["quadrature"].value = 4   # the callback solves again
    >>> round(ex.result.uncertainty.max_norm * 1e3, 4)
    0.1263
    """

    def _controls(self, w: Any) -> dict[str, Any]:
        t1, t2 = (round(x / DEG, 6) for x in EX1.theta_hat)
        return {
            "N1": w.Dropdown(options=PULSES, value=EX1.pulses[0], description="N1 pulses"),
            "N2": w.Dropdown(options=PULSES, value=EX1.pulses[1], description="N2 pulses"),
            "quadrature": w.ToggleButtons(options=(1, 2, 4), value=EX1.quadrature, description="counts/pulse"),
            "theta1_deg": w.FloatSlider(value=t1, min=-180, max=180, step=1, description="θ1 [deg]"),
            "theta2_deg": w.FloatSlider(value=t2, min=-180, max=180, step=1, description="θ2 [deg]"),
        }

    @staticmethod
    def compute(*, N1: int, N2: int, quadrature: int, theta1_deg: float, theta2_deg: float) -> Ex1Result:
        """Exercise 1 with these encoders and this configuration (the exam's link lengths)."""
        data = Ex1Data(EX1.l1, EX1.l2, (int(N1), int(N2)), (theta1_deg * DEG, theta2_deg * DEG), int(quadrature))
        return solve_ex1(data)

    def draw(self, result: Ex1Result) -> None:
        uncertainty_figure(result, fig=self.figure)

    def describe(self, result: Ex1Result) -> str:
        return summary("ex1", result, ["max_norm_mm", "worst_signs", "relative_det_J"])


class Ex2Explorer(_Explorer):
    """Exercise 2: joint ranges and velocity limits -> longest segment, minimum time, saturated joint.

    Examples
    --------
    >>> ex = Ex2Explorer()
    >>> ex.controls["V2"].value = 0.5
    >>> round(ex.result.timing.T, 4), ex.result.limiting_joints
    (3.4217, (0, 1))
    """

    size = (10.0, 4.2)

    def _controls(self, w: Any) -> dict[str, Any]:
        lo, hi = (round(x / DEG) for x in EX2.q1_range)
        return {
            "q1_range_deg": w.IntRangeSlider(value=(lo, hi), min=-180, max=360, step=5, description="q1 [deg]"),
            "q2_range": w.FloatRangeSlider(value=EX2.q2_range, min=0.05, max=2.0, step=0.05, description="q2 [m]"),
            "V1_deg_s": w.FloatSlider(value=round(EX2.V[0] / DEG, 6), min=5, max=180, step=5, description="V1 [deg/s]"),
            "V2": w.FloatSlider(value=EX2.V[1], min=0.05, max=3.0, step=0.05, description="V2 [m/s]"),
        }  # fmt: skip

    @staticmethod
    def compute(*, q1_range_deg: tuple[int, int], q2_range: tuple[float, float], V1_deg_s: float,
                V2: float) -> Ex2Result:  # fmt: skip
        """Exercise 2 with these ranges and limits."""
        lo, hi = q1_range_deg
        data = Ex2Data((lo * DEG, hi * DEG), (float(q2_range[0]), float(q2_range[1])), (V1_deg_s * DEG, float(V2)))
        return solve_ex2(data, closed_form=False)

    def draw(self, result: Ex2Result) -> None:
        self.figure.clear()
        a1, a2 = self.figure.subplots(1, 2, width_ratios=(1, 1.4))
        workspace_figure(result, ax=a1)
        speed_limits_figure(result, ax=a2)

    def describe(self, result: Ex2Result) -> str:
        return summary("ex2", result, ["L", "T", "limiting_joint", "saturated_fraction"])


class Ex3Explorer(_Explorer):
    """Exercise 3: gains, speed and acceleration bounds and the sample time -> the error and the 5 % test.

    Examples
    --------
    >>> ex = Ex3Explorer()
    >>> ex.controls["k_y"].value = 2.0       # below the smallest gain: misses the deadline
    >>> ex.result.meets_requirement
    False
    """

    size = (8.0, 3.8)

    def _controls(self, w: Any) -> dict[str, Any]:
        slider = dict(min=-1, max=2, step=0.01, base=10)
        return {
            "k_x": w.FloatLogSlider(value=3.0, description="k_x [1/s]", **slider),
            "k_y": w.FloatLogSlider(value=3.0, description="k_y [1/s]", **slider),
            "k_z": w.FloatLogSlider(value=3.0, description="k_z [1/s]", **slider),
            "v_max": w.FloatSlider(value=EX3.v_max, min=0.1, max=2.0, step=0.05, description="v_max [m/s]"),
            "a_max": w.FloatSlider(value=EX3.a_max, min=0.2, max=10.0, step=0.1, description="a_max [m/s²]"),
            "Tc": w.FloatLogSlider(value=1e-2, min=-3, max=-0.3, step=0.05, base=10, description="Tc [s]"),
        }

    @staticmethod
    def compute(*, k_x: float, k_y: float, k_z: float, v_max: float, a_max: float, Tc: float) -> Ex3Result:
        """Exercise 3 (:func:`~robotics_i.exercises.solve_ex3`) with these gains, bounds and sample time."""
        data = Ex3Data(v_max=float(v_max), a_max=float(a_max))
        return solve_ex3(data, gains=np.array([k_x, k_y, k_z], dtype=float), Tc=float(Tc), n_samples=401)

    def draw(self, result: Ex3Result) -> None:
        self.figure.clear()
        ax = self.figure.subplots()
        runs = {"continuous": result.run}
        if result.run_sampled is not None:
            runs[f"sampled, Tc = {self.controls['Tc'].value:.3g} s"] = result.run_sampled
        error_norm_axes(ax, runs, result.data.fraction, result.deadline, "error norm")
        top = 1.2 * float(np.linalg.norm(result.run.e[0])) * 1e3
        ax.set_ylim(0, top)

    def describe(self, result: Ex3Result) -> str:
        return summary("ex3", result, ["T", "e_ratio_after_deadline", "meets_requirement",
                                       "sampled_ratio_after_deadline", "sampled_stable"])  # fmt: skip


def summary(exercise: str, result: Any, keys: list[str]) -> str:
    """One line ``label = value`` of the given quantities (HTML), from the exercise's table of quantities."""
    table = TABLES[exercise]
    return "; ".join(f"{html.escape(table[k].label)} = <b>{html.escape(table[k].display(result))}</b>" for k in keys)
