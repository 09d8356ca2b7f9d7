"""Side-by-side benchmarks of robotics_i against established libraries (and of the book build).

Usage: ``make bench`` or ``.venv/bin/python benchmarks/run.py [--repeat N] [--no-book]``.

Each row is measured in this one run, as the median of ``--repeat`` repeats (the book rows: one
repeat, they take tens of seconds), and prints the ratio peer / ours (> 1: we are faster). Needs the
``crosscheck`` extra (roboticstoolbox-python, toppra), which ``make`` installs from the lock file.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def median_time(fn: Callable[[], object], repeat: int) -> float:
    fn()  # warm up (lambdify caches, imports)
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def fmt(t: float) -> str:
    return f"{t * 1e3:.1f} ms" if t < 1 else f"{t:.2f} s"


def bench_kinematics(repeat: int) -> list[tuple[str, float, str, float, str]]:
    import roboticstoolbox as rtb

    from robotics_i.kinematics import anthropomorphic_arm

    arm = anthropomorphic_arm(1.5, 1.0)
    robot = rtb.DHRobot([rtb.RevoluteDH(alpha=np.pi / 2), rtb.RevoluteDH(a=1.5), rtb.RevoluteDH(a=1.0)])
    ets = robot.ets()
    Q = np.random.default_rng(0).uniform(-np.pi, np.pi, size=(10_000, 3))

    def ours() -> None:
        arm.p(Q)
        arm.J(Q)

    def per_config() -> None:
        for q in Q:
            robot.fkine(q)
            robot.jacob0(q)

    def ets_loop() -> None:
        for q in Q:
            ets.fkine(q)
            ets.jacob0(q)

    def batch() -> None:  # the Toolbox's batch path is fkine on a trajectory; jacob0 takes one q
        robot.fkine(Q)
        for q in Q:
            ets.jacob0(q)

    t = median_time(ours, repeat)
    err = max(
        np.abs(arm.p(Q[:200]) - np.array([robot.fkine(q).t for q in Q[:200]])).max(),
        np.abs(arm.J(Q[:200]) - np.array([robot.jacob0(q)[:3] for q in Q[:200]])).max(),
    )
    acc = f"max abs diff {err:.0e}"
    name = "DH arm: f and J at 10,000 q"
    return [
        (f"{name} (vs DHRobot per q)", t, "DHRobot.fkine/jacob0 loop", median_time(per_config, repeat), acc),
        (f"{name} (vs ETS per q)", t, "ETS.fkine/jacob0 loop (C)", median_time(ets_loop, repeat), acc),
        (f"{name} (vs batch fkine)", t, "DHRobot.fkine(Q) + ETS.jacob0 loop", median_time(batch, repeat), acc),
    ]


def bench_closed_loop(repeat: int) -> list[tuple[str, float, str, float, str]]:
    import roboticstoolbox as rtb
    from scipy import integrate

    from robotics_i.control import simulate
    from robotics_i.exercises import solve_ex3

    res = solve_ex3(n_samples=11)
    robot = rtb.DHRobot([rtb.RevoluteDH(alpha=np.pi / 2), rtb.RevoluteDH(a=1.5), rtb.RevoluteDH(a=1.0)])
    ets = robot.ets()
    K = np.diag(res.K)
    traj, T = res.traj, res.traj.profile.T

    def law(t: float, q: np.ndarray) -> np.ndarray:
        e = traj.p_d(t) - ets.fkine(q).A[:3, 3]
        return np.linalg.solve(ets.jacob0(q)[:3], traj.pd_dot(t) + K @ e)

    def theirs() -> np.ndarray:
        sol = integrate.solve_ivp(law, (0, T), res.q0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=[T])
        return sol.y[:, -1]

    def ours() -> np.ndarray:
        return simulate(res.arm, traj, res.K, res.q0, n_samples=2).q[-1]

    exact = res.e0[1] * np.exp(-res.K[1] * T)
    e_ours = abs((traj.p_d(T) - res.arm.p(ours()))[1] - exact)
    e_theirs = abs((traj.p_d(T) - res.arm.p(theirs()))[1] - exact)
    acc = f"e_y(T) vs exact: ours {e_ours:.0e}, peer {e_theirs:.0e}"
    return [("ex. 3 closed loop to T (DOP853, rtol 1e-10)", median_time(ours, repeat),
             "same loop on ETS.fkine/jacob0", median_time(theirs, repeat), acc)]  # fmt: skip


def bench_min_time(repeat: int) -> list[tuple[str, float, str, float, str]]:
    import toppra as ta
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    from robotics_i.exercises import solve_ex2
    from robotics_i.timing import min_time_velocity_limited

    res = solve_ex2(closed_form=False)
    path, V = res.path, res.timing.V
    n = 1000
    ss = np.linspace(0, path.L, n + 1)
    sd0, sd1 = float(res.timing.sdot_max(0.0)), float(res.timing.sdot_max(path.L))

    def ours() -> float:
        return min_time_velocity_limited(path, V, n_grid=n + 1).T

    def theirs() -> float:
        spline = ta.SplineInterpolator(ss, path.q_of(ss))
        vel = constraint.JointVelocityConstraint(np.vstack([-V, V]).T)
        inst = algo.TOPPRA([vel], spline, gridpoints=ss, parametrizer="ParametrizeConstAccel")
        return inst.compute_trajectory(sd0, sd1).duration

    acc = f"T - 3 s: ours {abs(ours() - 3):.0e}, TOPP-RA {abs(theirs() - 3):.0e}"
    return [(f"ex. 2 minimum time, grid of {n + 1}", median_time(ours, repeat), "TOPP-RA (velocity limits only)",
             median_time(theirs, repeat), acc)]  # fmt: skip


def bench_import(repeat: int) -> list[tuple[str, float, str, float, str]]:
    def run(code: str) -> Callable[[], None]:
        return lambda: subprocess.run([sys.executable, "-c", code], check=True)

    ours = median_time(run("import robotics_i.exercises"), repeat)
    base = median_time(run("import numpy, sympy"), repeat)
    ctl = median_time(run("import control"), repeat)
    return [
        ("import robotics_i.exercises (the solvers)", ours, "import numpy, sympy", base, "the floor: numpy + sympy"),
        ("import robotics_i.exercises (the solvers)", ours, "import control", ctl, "python-control is imported lazily"),
    ]


def bench_book() -> list[tuple[str, float, str, float, str]]:
    import nbformat
    from nbclient import NotebookClient

    sys.path.insert(0, str(ROOT / "_ext"))
    import book_kernels  # the build's kernel settings (no Output-widget stall, IPC), for a like-for-like floor

    book_kernels.apply()
    jb = str(Path(sys.executable).with_name("jupyter-book"))
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp) / "repo"
        shutil.copytree(ROOT, work, ignore=shutil.ignore_patterns(".venv", "_build", ".git", "*.pyc"))
        t0 = time.perf_counter()
        subprocess.run([jb, "build", str(work), "-W", "-n", "--keep-going", "-q"], check=True, capture_output=True)
        build = time.perf_counter() - t0
        t0 = time.perf_counter()
        for nb_path in sorted((work / "book").glob("*.ipynb")):
            nb = nbformat.read(nb_path, as_version=4)
            NotebookClient(
                nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(nb_path.parent)}}
            ).execute()
        execute = time.perf_counter() - t0
    return [("book: execute the chapters alone (the floor)", execute, "cold jupyter-book build -W -n", build,
             "peer/ours = build cost over the floor")]  # fmt: skip


def bench_widgets(repeat: int) -> list[tuple[str, float]]:
    """One explorer update as a reader triggers it: solve again, redraw, render the PNG the notebook shows."""
    import io

    from robotics_i.explore import Ex1Explorer, Ex2Explorer, Ex3Explorer

    rows = []
    for cls, key, values in (
        (Ex1Explorer, "N1", (4096, 8192)),
        (Ex2Explorer, "V2", (0.5, 1.5)),
        (Ex3Explorer, "k_y", (2.0, 3.0)),
    ):
        ex = cls()
        state = {"i": 0}

        def one_update(ex=ex, key=key, values=values, state=state) -> None:
            state["i"] += 1
            ex.controls[key].value = values[state["i"] % 2]  # the control's callback solves and redraws
            ex.figure.savefig(io.BytesIO(), format="png")

        rows.append((f"{cls.__name__}: change {key}", median_time(one_update, repeat)))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--no-book", action="store_true", help="skip the (slow) book rows")
    args = ap.parse_args()
    rows = bench_kinematics(args.repeat) + bench_closed_loop(args.repeat) + bench_min_time(args.repeat)
    rows += bench_import(args.repeat)
    if not args.no_book:
        rows += bench_book()
    print(f"| benchmark (median of {args.repeat}) | ours | peer | peer time | peer / ours | accuracy |")
    print("|---|---|---|---|---|---|")
    for name, ours, peer, theirs, acc in rows:
        print(f"| {name} | {fmt(ours)} | {peer} | {fmt(theirs)} | {theirs / ours:.1f} | {acc} |")
    print(f"\n| widget update: solve + redraw + PNG (median of {args.repeat}) | time |\n|---|---|")
    for name, t in bench_widgets(args.repeat):
        print(f"| {name} | {fmt(t)} |")


if __name__ == "__main__":
    main()
