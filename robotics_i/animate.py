"""Animations of the two motions, as self-contained HTML/JavaScript (matplotlib's ``to_jshtml``).

The frames are PNG images embedded in the page with matplotlib's own JavaScript player, so they play
in a browser with no network and need no ffmpeg. Frame count and resolution are kept small so that a
chapter with an animation stays well under 5 MB.
"""

from __future__ import annotations

import re

import numpy as np
from matplotlib import pyplot as plt
from matplotlib.animation import FuncAnimation

from .exercises import Ex2Result, Ex3Result
from .plots import STYLE

__all__ = ["arm3d_animation", "rp_animation", "to_html"]


# matplotlib's player draws its buttons with Font Awesome loaded from a CDN; offline the buttons would
# be blank, so the stylesheet link is dropped and each icon replaced by a Unicode symbol.
_ICONS = {
    "fa fa-minus": "\u2212", "fa fa-fast-backward": "|\u25c0\u25c0", "fa fa-step-backward": "|\u25c0",
    "fa fa-play fa-flip-horizontal": "\u25c0", "fa fa-pause": "\u2016", "fa fa-play": "\u25b6",
    "fa fa-step-forward": "\u25b6|", "fa fa-fast-forward": "\u25b6\u25b6|", "fa fa-plus": "+",
}  # fmt: skip


def to_html(anim: FuncAnimation, fps: int = 12) -> str:
    """The animation as one HTML fragment with embedded frames and player controls, no remote resource."""
    html = anim.to_jshtml(fps=fps, embed_frames=True, default_mode="once")
    plt.close(anim._fig)  # type: ignore[attr-defined]
    html = re.sub(r'<link rel="stylesheet"[^>]*font-awesome[^>]*>', "", html)
    html = re.sub(r'<i class="(fa [^"]+)"></i>', lambda m: _ICONS.get(m.group(1), "?"), html)
    if "://" in html.replace("http://www.w3.org", ""):
        raise RuntimeError("the animation HTML still refers to a remote resource")
    return html


def rp_animation(res: Ex2Result, frames: int = 48, dpi: int = 60) -> FuncAnimation:
    """The RP robot travelling A-B in minimum time: the arm, the sliding joint 2, the path speed."""
    m = res.timing.sample(np.linspace(0.0, res.timing.T, frames))
    p = res.arm.p(m.q)
    ws, seg = res.workspace, res.segment
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(5.0, 4.4), dpi=dpi, layout="constrained")
        b = ws.boundary(300)
        ax.fill(b[:, 0], b[:, 1], fc="#e8f0f8", ec="#1f77b4", lw=1)
        ax.plot(*np.c_[seg.A, seg.B], color="#7f7f7f", lw=4, alpha=0.4)
        (guide,) = ax.plot([], [], color="#555555", lw=9, solid_capstyle="butt")  # the fixed sleeve of joint 2
        (slider,) = ax.plot([], [], color="#d62728", lw=3)  # the sliding link
        (trace,) = ax.plot([], [], color="#d62728", lw=1.2)
        (tip,) = ax.plot([], [], "o", color="#d62728")
        ax.plot(0, 0, "ks", ms=8)
        text = ax.text(0.02, 0.98, "", transform=ax.transAxes, va="top", fontsize=9, family="monospace")
        pts = np.concatenate([b, [[0.0, 0.0]]])
        lo, hi = np.nanmin(pts, axis=0) - 0.08 * ws.r_max, np.nanmax(pts, axis=0) + 0.08 * ws.r_max
        ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), xlabel="x [m]", ylabel="y [m]", title="minimum-time motion")
        ax.set_aspect("equal")

        def draw(k: int):  # matplotlib calls it with a frame number
            d = np.array([np.cos(m.q[k, 0]), np.sin(m.q[k, 0])])
            guide.set_data(*np.c_[[0, 0], ws.r_min * d])
            slider.set_data(*np.c_[0.2 * ws.r_min * d, p[k]])
            trace.set_data(p[: k + 1, 0], p[: k + 1, 1])
            tip.set_data([p[k, 0]], [p[k, 1]])
            text.set_text(
                f"t = {m.t[k]:5.2f} s\nspeed {m.sdot[k]:5.3f} m/s\n"
                f"q1' {np.degrees(m.qdot[k, 0]):5.1f} deg/s\nq2' {m.qdot[k, 1]:+5.3f} m/s"
            )
            return guide, slider, trace, tip, text

        return FuncAnimation(fig, draw, frames=frames, blit=False)


def arm3d_animation(res: Ex3Result, frames: int = 48, dpi: int = 60) -> FuncAnimation:
    """The 3R arm starting off the path and converging onto it under the kinematic controller."""
    run = res.run
    idx = np.linspace(0, run.t.size - 1, frames).round().astype(int)
    pts = res.arm.link_points(run.q[idx])
    n = np.linalg.norm(run.e, axis=1)
    A, B = res.traj.A, res.traj.B
    with plt.rc_context(STYLE):
        fig = plt.figure(figsize=(6.0, 5.0), dpi=dpi, layout="constrained")
        ax = fig.add_subplot(projection="3d")
        ax.plot(*np.c_[A, B], color="#7f7f7f", lw=3, alpha=0.6)
        (arm,) = ax.plot([], [], [], "-o", color="#1f77b4", lw=3, ms=4)
        (trace,) = ax.plot([], [], [], color="#d62728", lw=1.2)
        (goal,) = ax.plot([], [], [], "x", color="k", ms=8)
        text = ax.text2D(0.02, 0.95, "", transform=ax.transAxes, fontsize=9, family="monospace")
        allp = np.concatenate([pts.reshape(-1, 3), run.p_d])
        lo, hi = allp.min(axis=0) - 0.2, allp.max(axis=0) + 0.2
        ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), zlim=(lo[2], hi[2]), xlabel="x", ylabel="y", zlabel="z")
        ax.set_box_aspect(hi - lo)
        ax.locator_params(nbins=4)
        ax.view_init(elev=22, azim=-60)

        def draw(k: int):  # matplotlib calls it with a frame number
            i = idx[k]
            arm.set_data_3d(*pts[k].T)
            trace.set_data_3d(*run.p[: i + 1].T)
            goal.set_data_3d([run.p_d[i, 0]], [run.p_d[i, 1]], [run.p_d[i, 2]])
            text.set_text(f"t = {run.t[i]:4.2f} s   |e| = {n[i] * 1e3:6.1f} mm")
            return arm, trace, goal, text

        return FuncAnimation(fig, draw, frames=frames, blit=False)
