"""Figures of the workbook, one function per question a figure answers.

Each function takes a solved exercise and returns a matplotlib ``Figure``
(axes labelled, units given); nothing here computes anything the solvers do
not already provide, except sampling their results on a time or path grid.
matplotlib is imported when this module is.
"""

from __future__ import annotations

import functools
import inspect
import typing
from collections.abc import Callable
from typing import Any, ParamSpec

import numpy as np
from matplotlib import pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon
from matplotlib.typing import RcKeyType

from . import _validate as v
from .control import ClosedLoopRun
from .exercises import Ex1Result, Ex2Result, Ex3Result
from .timing import TimedJointMotion
from .uncertainty import image_polygon, worst_case_error

P = ParamSpec("P")

__all__ = [
    "arm3d_figure",
    "discrete_vs_continuous_figure",
    "error_components_figure",
    "error_norm_axes",
    "error_norm_figure",
    "executed_path_figure",
    "joint_motion_figure",
    "linearisation_figure",
    "path_timing_figure",
    "singularity_figure",
    "speed_limits_figure",
    "uncertainty_figure",
    "workspace_figure",
]

_BLUE, _RED, _GREEN, _GREY, _ORANGE = "#1f77b4", "#d62728", "#2ca02c", "#7f7f7f", "#ff7f0e"

# read at the width of a book page: larger type than matplotlib's default
STYLE: dict[RcKeyType, Any] = {
    "font.size": 11, "axes.titlesize": 12, "legend.fontsize": 9, "figure.dpi": 110, "savefig.dpi": 110,
}  # fmt: skip


def _styled(fn: Callable[P, Figure]) -> Callable[P, Figure]:
    """Draw with :data:`STYLE`, after checking that the first argument is the solved exercise the figure needs."""
    first = next(iter(inspect.signature(fn).parameters))
    expected = typing.get_type_hints(fn)[first]

    @functools.wraps(fn)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> Figure:
        if not args or not isinstance(args[0], expected):
            got = type(args[0]).__name__ if args else "nothing"
            raise v.InvalidParameterError(first, f"must be an {expected.__name__} (a solved exercise), got {got}")
        with plt.rc_context(STYLE):
            return fn(*args, **kwargs)

    return wrapper


def _fig(w: float = 7.5, h: float = 4.0, fig: Figure | None = None, **kw: Any) -> tuple[Figure, Any]:
    """A new figure, or ``fig`` cleared and re-divided (the explorers redraw into one figure)."""
    if fig is None:
        fig, ax = plt.subplots(figsize=(w, h), layout="constrained", **kw)
        return fig, ax
    fig.clear()
    return fig, fig.subplots(**kw)


def _axes(ax: Axes | None, w: float, h: float) -> tuple[Figure, Axes]:
    """Draw into ``ax`` if given (part of a larger figure), else into a new figure."""
    if ax is None:
        return _fig(w, h)
    return ax.get_figure(), ax  # type: ignore[return-value]  # an Axes of a Figure, never of a SubFigure here


# ------------------------------------------------------------------------ exercise 1


@_styled
def uncertainty_figure(res: Ex1Result, *, fig: Figure | None = None) -> Figure:
    """The joint-resolution box (left) and its image through ``J(theta_hat)`` (right), with the corners."""
    u = res.uncertainty
    fig, (a1, a2) = _fig(9.0, 4.2, fig=fig, ncols=2)
    box = image_polygon(np.eye(2), u.resolution) * 1e3
    a1.add_patch(Polygon(box, closed=True, fc="#dbe9f6", ec=_BLUE))
    img = image_polygon(u.J, u.resolution) * 1e3
    a2.add_patch(Polygon(img, closed=True, fc="#dbe9f6", ec=_BLUE, label="image of the box (linear)"))
    for c in u.corners:
        worst = c is u.worst or np.allclose(c.dp, -u.worst.dp)
        col = _RED if worst else _GREY
        sg = "".join("+" if s > 0 else "-" for s in c.signs)
        tip = (c.dq[0] * 1e3, c.dq[1] * 1e3)
        a1.annotate("", xy=tip, xytext=(0, 0), arrowprops={"arrowstyle": "->", "color": col})
        a1.text(*(c.dq * 1e3 * 1.1), sg, ha="center", va="center", color=col)
        tip = (c.dp[0] * 1e3, c.dp[1] * 1e3)
        a2.annotate("", xy=tip, xytext=(0, 0), arrowprops={"arrowstyle": "->", "color": col, "lw": 1.5})
        a2.plot(*(c.dp_nonlinear * 1e3), "o", mfc="none", color=col, ms=7)
        if c.signs[0] > 0:  # opposite corners have opposite images: label one of each pair
            a2.annotate(f"{sg}: {c.norm * 1e3:.4f} mm", c.dp * 1e3, xytext=(10, 0), textcoords="offset points",
                        ha="left", va="center", color=col, fontsize=9)  # fmt: skip
    a2.plot([], [], "o", mfc="none", color=_GREY, label="exact $f(\\hat\\theta+\\Delta\\theta)-f(\\hat\\theta)$")
    a1.set(xlabel=r"$\Delta\theta_1$ [mrad]", ylabel=r"$\Delta\theta_2$ [mrad]", title="joint resolution box")
    a2.set(xlabel=r"$\Delta p_x$ [mm]", ylabel=r"$\Delta p_y$ [mm]", title="Cartesian uncertainty")
    for a, pts in ((a1, box), (a2, img)):
        m = 1.35 * np.abs(pts).max()
        a.set_xlim(-m, m)
        a.set_ylim(-m, m)
        a.set_aspect("equal")
        a.axhline(0, color="k", lw=0.5)
        a.axvline(0, color="k", lw=0.5)
    a2.legend(loc="lower right", fontsize=9)
    return fig


@_styled
def linearisation_figure(res: Ex1Result, scales: np.ndarray | None = None) -> Figure:
    """How far the linearised worst case is from the exact one as the joint box grows."""
    u = res.uncertainty
    k = np.logspace(0, 3, 31) if scales is None else v.samples(scales, "scales")
    if k.ndim != 1 or k.size < 2 or np.any(k <= 0):
        raise v.InvalidParameterError("scales", "must be at least two positive box scale factors")
    lin, nonlin = [], []
    for f in k:
        r = worst_case_error(res.arm, u.q_hat, u.resolution * f)
        lin.append(r.max_norm)
        nonlin.append(max(np.linalg.norm(c.dp_nonlinear - c.dp) for c in r.corners))
    fig, ax = _fig(6.5, 3.8)
    ax.loglog(k, np.array(lin) * 1e3, color=_BLUE, label=r"worst case $\max\|J\Delta\theta\|$")
    ax.loglog(k, np.array(nonlin) * 1e3, color=_RED, label="largest linearisation error at a corner")
    ax.axvline(1, color=_GREY, ls=":", lw=1)
    ax.text(1.1, ax.get_ylim()[0] * 3, "the exam's encoders", color=_GREY, fontsize=9)
    ax.set(xlabel="box size / encoder resolution", ylabel="[mm]", title="first order vs exact error")
    ax.legend(fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    return fig


# ------------------------------------------------------------------------ exercise 2


@_styled
def workspace_figure(res: Ex2Result, *, ax: Axes | None = None) -> Figure:
    """The RP workspace with the longest segment A-B and the point E where it touches the inner circle."""
    ws, seg = res.workspace, res.segment
    fig, ax = _axes(ax, 6.0, 5.0)
    b = ws.boundary(400)
    ax.fill(b[:, 0], b[:, 1], fc="#e8f0f8", ec=_BLUE, lw=1.2, label="workspace")
    ax.plot(*np.c_[seg.A, seg.B], color=_RED, lw=2.2, label=f"A-B, L = {seg.length:.4f} m")
    for name, P, off in (("A", seg.A, (6, -12)), ("B", seg.B, (-14, 6))):
        ax.plot(*P, "o", color=_RED)
        ax.annotate(name, (P[0], P[1]), xytext=off, textcoords="offset points", fontsize=12, color=_RED)
    if seg.touch is not None:
        E = seg.touch
        ax.plot([0, E[0]], [0, E[1]], ":", color=_GREY)
        ax.plot(*E, "s", color=_GREEN)
        ax.annotate("E", (E[0], E[1]), xytext=(6, 4), textcoords="offset points", fontsize=12, color=_GREEN)
    ax.plot(0, 0, "k+", ms=10)
    ax.set(xlabel="x [m]", ylabel="y [m]", title=f"longest straight path ({seg.family})")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=9)
    return fig


def _samples(res: Ex2Result, n: int = 1201) -> TimedJointMotion:
    return res.timing.sample(np.linspace(0.0, res.timing.T, n))


@_styled
def executed_path_figure(res: Ex2Result) -> Figure:
    """The Cartesian path traced by the planned joint motion, against the desired segment."""
    m = _samples(res)
    p = res.arm.p(m.q)
    seg = res.segment
    d = (seg.B - seg.A) / seg.length
    n = np.array([-d[1], d[0]])
    dev = np.abs((p - seg.A) @ n).max()
    fig, ax = _fig(6.0, 5.0)
    b = res.workspace.boundary(400)
    ax.plot(b[:, 0], b[:, 1], color=_BLUE, lw=0.8)
    ax.plot(*np.c_[seg.A, seg.B], color=_GREY, lw=6, alpha=0.35, label="desired segment")
    ax.plot(p[:, 0], p[:, 1], color=_RED, lw=1.5, label=r"$f(q(t))$, planned motion")
    ax.plot(p[::100, 0], p[::100, 1], "o", color=_RED, ms=3, label=f"every {100 * m.t[1]:.3g} s")
    ax.set(xlabel="x [m]", ylabel="y [m]", title=f"largest distance from the line: {dev:.1e} m")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=9)
    return fig


@_styled
def path_timing_figure(res: Ex2Result) -> Figure:
    """The timing law s(t) and the path speed sdot(t)."""
    m = _samples(res)
    fig, (a1, a2) = _fig(7.5, 3.6, ncols=2)
    a1.plot(m.t, m.s, color=_BLUE)
    a1.set(xlabel="t [s]", ylabel="s [m]", title="timing law s(t)")
    a2.plot(m.t, m.sdot, color=_RED)
    i = int(np.argmin(m.sdot))
    a2.plot(m.t[i], m.sdot[i], "o", color=_GREEN)
    a2.annotate(f"min {res.min_path_speed:.4f} m/s (at E)", (m.t[i], m.sdot[i]), xytext=(0, 12),
                textcoords="offset points", ha="center", fontsize=9)  # fmt: skip
    a2.set(xlabel="t [s]", ylabel=r"$\dot s$ [m/s]", title="path speed", ylim=(0, None))
    for a in (a1, a2):
        a.grid(alpha=0.3)
    return fig


@_styled
def joint_motion_figure(res: Ex2Result) -> Figure:
    """Joint positions and velocities of the minimum-time motion, with the velocity limits."""
    m = _samples(res)
    V = res.timing.V
    fig, axes = _fig(8.0, 5.2, nrows=2, ncols=2, sharex=True)
    names = [("q_1", "deg", 180 / np.pi), ("q_2", "m", 1.0)]
    vunits = ["deg/s", "m/s"]
    for i, (nm, unit, f) in enumerate(names):
        axes[i, 0].plot(m.t, m.q[:, i] * f, color=_BLUE)
        axes[i, 0].set(ylabel=f"${nm}$ [{unit}]")
        axes[i, 1].plot(m.t, m.qdot[:, i] * f, color=_RED)
        for sgn in (1, -1):
            axes[i, 1].axhline(sgn * V[i] * f, color=_GREY, ls="--", lw=1)
        axes[i, 1].set(ylabel=rf"$\dot {nm}$ [{vunits[i]}]", ylim=(-1.15 * V[i] * f, 1.15 * V[i] * f))
    axes[1, 0].set_xlabel("t [s]")
    axes[1, 1].set_xlabel("t [s]")
    axes[0, 1].set_title("velocities (limits dashed)")
    axes[0, 0].set_title("positions")
    for a in axes.ravel():
        a.grid(alpha=0.3)
    return fig


@_styled
def speed_limits_figure(res: Ex2Result, *, ax: Axes | None = None) -> Figure:
    """The speed each joint allows along the path, ``V_i / |q_i'(s)|``; the lower envelope is the optimum."""
    tm, path = res.timing, res.path
    x = np.linspace(path.lo, path.hi, 1201)
    s = x - path.lo
    lim = tm.sdot_limits(x)
    fig, ax = _axes(ax, 7.0, 3.8)
    for i, col in enumerate((_BLUE, _ORANGE)):
        ax.plot(s, lim[:, i], color=col, label=f"joint {i + 1}: $V_{i + 1}/|q_{i + 1}'(s)|$")
    ax.plot(s, tm.sdot_max(x), color="k", lw=2.5, alpha=0.35, label=r"$\dot s_{\max}(s)$ (used)")
    for lo, hi, j in zip(tm.breaks[:-1], tm.breaks[1:], tm.saturated, strict=True):
        ax.axvspan(lo - path.lo, hi - path.lo, color=(_BLUE, _ORANGE)[j], alpha=0.08)
    top = 3.0 * float(np.nanmax(tm.sdot_max(x)))
    ax.set(xlabel="s [m]", ylabel="speed [m/s]", ylim=(0, top), title="which joint limits the speed (shaded)")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    return fig


# ------------------------------------------------------------------------ exercise 3


@_styled
def arm3d_figure(res: Ex3Result) -> Figure:
    """The arm at theta(0), the desired path A-B and the path the end effector actually follows."""
    pts = res.arm.link_points(res.q0)
    fig = plt.figure(figsize=(6.5, 5.5), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    ax.plot(*pts.T, "-o", color=_BLUE, lw=3, ms=5, label=r"arm at $\theta(0)$")
    A, B = res.traj.A, res.traj.B
    ax.plot(*np.c_[A, B], color=_GREY, lw=3, alpha=0.6, label="desired path A-B")
    ax.plot(*res.run.p.T, color=_RED, lw=1.5, label="end effector (controlled)")
    ax.plot([0, 0], [0, 0], [-0.5, 1.5], "k:", lw=1, label="axis of joint 1")
    for name, P in (("A", A), ("B", B)):
        ax.text(*P, f" {name}", color="k")
    ax.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m]")
    ax.set_box_aspect((1.2, 2.4, 1.0))
    ax.view_init(elev=22, azim=-60)
    ax.legend(fontsize=8, loc="upper right")
    return fig


@_styled
def error_components_figure(res: Ex3Result) -> Figure:
    """The three Cartesian error components over time (the sketch the exam asks for)."""
    run = res.run
    fig, ax = _fig(7.0, 3.8)
    for i, (nm, col) in enumerate(zip("xyz", (_BLUE, _RED, _GREEN), strict=True)):
        ax.plot(run.t, run.e[:, i] * 1e3, color=col, lw=2 if i == 1 else 1.2, label=f"$e_{nm}$")
    ax.axvline(res.deadline, color=_GREY, ls=":")
    ax.set(xlabel="t [s]", ylabel="error [mm]", title="Cartesian error components")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def error_norm_axes(ax: Axes, runs: dict[str, ClosedLoopRun], fraction: float, deadline: float, title: str) -> None:
    """Draw ``|e(t)|`` of one or more runs (label -> run) with the bound ``fraction |e(0)|`` and the deadline."""
    n0 = float(np.linalg.norm(next(iter(runs.values())).e[0]))
    for (label, run), col, lw in zip(runs.items(), (_RED, "k", _BLUE), (2.0, 1.0, 1.0), strict=False):
        ax.plot(run.t, np.linalg.norm(run.e, axis=1) * 1e3, color=col, lw=lw, label=label)
    ax.axhline(fraction * n0 * 1e3, color=_GREY, ls="--", label=f"{fraction:.0%} of $\\|e(0)\\|$")
    ax.axvline(deadline, color=_BLUE, ls=":", label=f"deadline {deadline:.4f} s")
    ax.set(xlabel="t [s]", ylabel="[mm]", title=title)
    ax.legend()
    ax.grid(alpha=0.3)


@_styled
def error_norm_figure(res: Ex3Result) -> Figure:
    """``|e(t)|`` with the required bound and the deadline."""
    fig, ax = _fig(7.0, 3.8)
    error_norm_axes(ax, {r"$\|e(t)\|$": res.run}, res.data.fraction, res.deadline, "error norm with the smallest gains")
    if res.e_ratio_at_deadline is not None:
        ax.plot(res.deadline, res.e_ratio_at_deadline * np.linalg.norm(res.e0) * 1e3, "o", color=_BLUE)
    return fig


@_styled
def singularity_figure(res: Ex3Result) -> Figure:
    """``det J`` and the distances to the singular sets along the motion, and the joint velocities."""
    run = res.run
    a2, a3 = res.arm.values[:2]
    fig, (a1, a2x) = _fig(8.5, 3.8, ncols=2)
    a1.plot(run.t, run.det_J, color="k", label=r"$\det J(\theta(t))$ [m$^3$]")
    a1.plot(run.t, run.dist_z0, color=_BLUE, label="distance from axis $z_0$ [m]")
    a1.plot(run.t, (a2 + a3) - run.reach, color=_ORANGE, label="margin to outer reach [m]")
    a1.plot(run.t, run.reach - abs(a2 - a3), color=_GREEN, label="margin to inner reach [m]")
    a1.axhline(0, color=_GREY, lw=0.8)
    a1.set(xlabel="t [s]", title="distance from singularities")
    a1.legend(fontsize=8)
    for i, col in enumerate((_BLUE, _RED, _GREEN)):
        a2x.plot(run.t, run.qdot[:, i], color=col, label=rf"$\dot\theta_{i + 1}$")
    a2x.axhline(0, color=_GREY, lw=0.8)
    a2x.set(xlabel="t [s]", ylabel="[rad/s]", title="joint velocities")
    a2x.legend(fontsize=9)
    for a in (a1, a2x):
        a.grid(alpha=0.3)
    return fig


@_styled
def discrete_vs_continuous_figure(res: Ex3Result, run_d: ClosedLoopRun) -> Figure:
    """The sampled implementation beside the continuous law: ``e_y`` and their difference."""
    run = res.run
    fig, (a1, a2) = _fig(8.5, 3.6, ncols=2)
    a1.plot(run.t, run.e[:, 1] * 1e3, color=_RED, lw=2, label="continuous")
    a1.plot(run_d.t[::20], run_d.e[::20, 1] * 1e3, ".", color="k", ms=3, label="sampled (every 20th sample)")
    a1.set(xlabel="t [s]", ylabel=r"$e_y$ [mm]", title="continuous vs sampled law")
    a1.legend(fontsize=9)
    cont = np.stack([np.interp(run_d.t, run.t, run.e[:, i]) for i in range(run.e.shape[1])], axis=1)
    diff = run_d.e - cont
    a2.plot(run_d.t, np.linalg.norm(diff, axis=1) * 1e3, color=_BLUE)
    a2.set(xlabel="t [s]", ylabel="[mm]", title="|sampled - continuous| error")
    for a in (a1, a2):
        a.grid(alpha=0.3)
    return fig
