"""Command line: ``robotics-i solve ex1|ex2|ex3 [options] [--json]`` and ``robotics-i check``.

Every option defaults to the exam's datum.  Lengths are in m, angles in
degrees on the command line (converted to radians once, here), and the JSON
output is in SI units (lengths in m, angles in rad) except keys ending in
``_mm``.  Bad input prints one line naming the option and its allowed range
on stderr and exits with status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from typing import Any, NoReturn

import numpy as np

from .exam import EX1, EX2, EX3, Ex1Data, Ex2Data, Ex3Data
from .kinematics import SingularConfigurationError, UnreachablePointError

__all__ = ["data_dict", "ex1_dict", "ex2_dict", "ex3_dict", "main"]

DEG = math.pi / 180.0


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def _number(kind: str, check: Callable[[float], bool] | None = None) -> Callable[[str], float]:
    def parse(text: str) -> float:
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a number {kind}, got {text!r}") from None
        if not math.isfinite(x) or (check is not None and not check(x)):
            raise argparse.ArgumentTypeError(f"must be a number {kind}, got {text!r}")
        return x

    parse.__name__ = "number"
    return parse


_positive = _number("> 0", lambda x: x > 0)
_nonneg = _number(">= 0", lambda x: x >= 0)
_real = _number("(finite)")
_fraction = _number("in (0, 1)", lambda x: 0 < x < 1)


def _integer(minimum: int) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            n = minimum - 1
        if n < minimum:
            raise argparse.ArgumentTypeError(f"must be an integer >= {minimum}, got {text!r}")
        return n

    parse.__name__ = "integer"
    return parse


_pulses = _integer(1)
_seed = _integer(0)


# the solvers name their parameters; the command line reports them under the option that set them
_Q2 = "q2 range [r_min, r_max]"
_OPTION = {
    "q2_range": "--q2-range", _Q2: "--q2-range", f"{_Q2} (low end)": "--q2-range", f"{_Q2} (high end)": "--q2-range",
    "A": "--A", "B": "--B", "A, B": "--A/--B",
}  # fmt: skip


def _fail(option: str, message: str) -> NoReturn:
    sys.stderr.write(f"robotics-i: error: argument {option}: {message}\n")
    raise SystemExit(2)


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _jsonable(val) for k, val in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(val) for val in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, np.bool_ | bool):
        return bool(x)
    if isinstance(x, np.integer | int):
        return int(x)
    if isinstance(x, np.floating | float):
        return float(x)
    return x


# ----------------------------------------------------------------------------- results


def ex1_dict(res) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The JSON object of an exercise-1 result (SI units, ``_mm`` keys in mm)."""
    u = res.uncertainty
    return _jsonable({
        "q_hat": u.q_hat, "p_hat": u.p_hat, "J": u.J, "dtheta": u.resolution,
        "corners": [
            {"signs": list(c.signs), "dp_mm": c.dp * 1e3, "norm_mm": c.norm * 1e3,
             "dp_nonlinear_mm": c.dp_nonlinear * 1e3, "norm_nonlinear_mm": c.norm_nonlinear * 1e3}
            for c in u.corners
        ],
        "worst_signs": list(u.worst.signs),
        "max_norm_mm": u.max_norm * 1e3,
        "max_norm_nonlinear_mm": u.max_norm_nonlinear * 1e3,
    })  # fmt: skip


def ex2_dict(res) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The JSON object of an exercise-2 result (SI units)."""
    seg, tm = res.segment, res.timing
    return _jsonable({
        "A": seg.A, "B": seg.B, "L": seg.length, "segment_family": seg.family,
        "touch_point": None if seg.touch is None else seg.touch,
        "q_A": res.q_A, "q_E": res.q_E, "q_B": res.q_B,
        "T": tm.T, "saturated_fraction": tm.saturated_fraction,
        "switch_points_s": tm.breaks[1:-1], "max_abs_qdot": res.max_abs_qdot,
        "velocity_limits": tm.V, "min_path_speed": res.min_path_speed,
    })  # fmt: skip


def ex3_dict(res) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The JSON object of an exercise-3 result (SI units)."""
    prof, run = res.traj.profile, res.run
    return _jsonable({
        "L": prof.L, "T": prof.T, "T_s": prof.T_s, "v_peak": prof.v_peak, "profile": prof.kind,
        "p0": res.p0, "e0": res.e0, "deadline": res.deadline, "k_min": list(res.k_min),
        "K_used": res.K, "e_ratio_at_deadline": res.e_ratio_at_deadline,
        "min_abs_det_J": float(np.abs(run.det_J).min()), "min_dist_z0": float(run.dist_z0.min()),
        "path_min_dist_z0": res.path_dist_z0,
        "reach_range": [float(run.reach.min()), float(run.reach.max())],
        "joints_move": list(res.joints_move), "joints_at_rest_at_t0": list(res.joints_at_rest_at_start),
    })  # fmt: skip


def _fmt(x: Any, nd: int = 4) -> str:
    if x is None:
        return "any > 0"
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return f"{round(float(a), nd) + 0.0:.{nd}f}"
    return "(" + ", ".join(f"{round(float(val), nd) + 0.0:.{nd}f}" for val in a.ravel()) + ")"


def _table(rows: Sequence[tuple[str, str, str]]) -> str:
    w = max(len(r[0]) for r in rows)
    return "\n".join(f"{a:<{w}}  {b} {c}".rstrip() for a, b, c in rows)


def _ex1_text(res) -> str:  # type: ignore[no-untyped-def]
    u = res.uncertainty
    rows = [
        ("nominal configuration", _fmt(np.degrees(u.q_hat), 2), "deg"),
        ("p_hat", _fmt(u.p_hat), "m"),
        ("joint resolution dtheta", _fmt(u.resolution, 6), "rad"),
        ("J(theta_hat) rows", _fmt(u.J[0]) + " " + _fmt(u.J[1]), "m"),
    ]
    for c in u.corners:
        sg = " ".join("+" if s > 0 else "-" for s in c.signs)
        rows.append((f"corner ({sg}) J dtheta", _fmt(c.dp * 1e3) + f"  |.| = {c.norm * 1e3:.4f}", "mm"))
    rows += [
        ("max |dp| (linearised, exact)", f"{u.max_norm * 1e3:.4f}", "mm"),
        ("max |dp| (nonlinear, at corners)", f"{u.max_norm_nonlinear * 1e3:.4f}", "mm"),
    ]
    return _table(rows)


def _ex2_text(res) -> str:  # type: ignore[no-untyped-def]
    seg, tm = res.segment, res.timing
    sat = ", ".join(f"joint {i + 1}: {f:.1%}" for i, f in enumerate(tm.saturated_fraction))
    rows = [
        ("A", _fmt(seg.A), "m"), ("B", _fmt(seg.B), "m"),
        ("L (longest segment)", _fmt(seg.length), f"m  [{seg.family}]"),
        ("touches inner circle at", "no" if seg.touch is None else _fmt(seg.touch), "" if seg.touch is None else "m"),
        ("q_A", f"({np.degrees(res.q_A[0]):.2f} deg, {res.q_A[1]:.4f} m)", ""),
        ("q_E", f"({np.degrees(res.q_E[0]):.2f} deg, {res.q_E[1]:.4f} m)", ""),
        ("q_B", f"({np.degrees(res.q_B[0]):.2f} deg, {res.q_B[1]:.4f} m)", ""),
        ("minimum time T", f"{tm.T:.4f}", "s"),
        ("saturated (fraction of path)", sat, ""),
        ("max |q1dot|, limit", f"{np.degrees(res.max_abs_qdot[0]):.4f}, {np.degrees(tm.V[0]):.4f}", "deg/s"),
        ("max |q2dot|, limit", f"{res.max_abs_qdot[1]:.4f}, {tm.V[1]:.4f}", "m/s"),
        ("min path speed", f"{res.min_path_speed:.4f}", "m/s"),
    ]  # fmt: skip
    return _table(rows)


def _ex3_text(res) -> str:  # type: ignore[no-untyped-def]
    d = ex3_dict(res)
    yes = lambda b: "yes" if b else "no"  # noqa: E731
    rows = [
        ("path length L", _fmt(d["L"]), "m"),
        ("profile", d["profile"], f"(blend {d['T_s']:.4f} s, peak speed {d['v_peak']:.4f} m/s)"),
        ("nominal motion time T", _fmt(d["T"]), "s"),
        ("p(0)", _fmt(d["p0"]), "m"), ("e(0)", _fmt(d["e0"]), "m"),
        ("deadline", _fmt(d["deadline"]), "s"),
        ("smallest gains k_x, k_y, k_z", ", ".join(_fmt(k) for k in res.k_min), "1/s"),
        ("|e(deadline)| / |e(0)| (simulated)", _fmt(d["e_ratio_at_deadline"], 6), ""),
        ("min |det J| along the motion", _fmt(d["min_abs_det_J"]), "m^3"),
        ("min distance from z0 (motion, path)", f"{d['min_dist_z0']:.4f}, {d['path_min_dist_z0']:.4f}", "m"),
        ("joints move (1, 2, 3)", ", ".join(yes(b) for b in d["joints_move"]), ""),
        ("joints at rest at t = 0", ", ".join(yes(b) for b in d["joints_at_rest_at_t0"]), ""),
    ]  # fmt: skip
    return _table(rows)


# ------------------------------------------------------------------------------ parser


def _parser() -> _Parser:
    p = _Parser(prog="robotics-i", description="Solve and check the Robotics I exam of 9 January 2015.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    solve = sub.add_parser("solve", help="solve one exercise (options default to the exam's data)")
    ex = solve.add_subparsers(dest="exercise", required=True, parser_class=_Parser)

    e1 = ex.add_parser("ex1", help="encoder resolution -> Cartesian uncertainty of a 2R arm")
    e1.add_argument("--l1", type=_positive, default=EX1.l1, metavar="M", help="link 1 length (m)")
    e1.add_argument("--l2", type=_positive, default=EX1.l2, metavar="M", help="link 2 length (m)")
    e1.add_argument("--pulses", type=_pulses, nargs=2, default=list(EX1.pulses), metavar=("N1", "N2"))
    e1.add_argument("--theta-deg", type=_real, nargs=2, default=[round(x / DEG, 9) for x in EX1.theta_hat],
                    metavar=("T1", "T2"), help="nominal configuration (deg)")  # fmt: skip
    e1.add_argument("--quadrature", type=int, choices=(1, 2, 4), default=EX1.quadrature)

    e2 = ex.add_parser("ex2", help="RP robot: longest straight path and its minimum-time motion")
    e2.add_argument("--q1-range-deg", type=_real, nargs=2, default=[round(x / DEG, 9) for x in EX2.q1_range],
                    metavar=("LO", "HI"), help="range of joint 1 (deg), HI - LO <= 360")  # fmt: skip
    e2.add_argument("--q2-range", type=_nonneg, nargs=2, default=list(EX2.q2_range), metavar=("LO", "HI"),
                    help="range of joint 2 (m), 0 < LO < HI")  # fmt: skip
    e2.add_argument("--v1-deg-s", type=_positive, default=round(EX2.V[0] / DEG, 9), metavar="V1")
    e2.add_argument("--v2", type=_positive, default=EX2.V[1], metavar="V2", help="(m/s)")

    e3 = ex.add_parser("ex3", help="3R arm: kinematic control along a trapezoidal straight path")
    e3.add_argument("--a2", type=_positive, default=EX3.a2, metavar="M")
    e3.add_argument("--a3", type=_positive, default=EX3.a3, metavar="M")
    e3.add_argument("--A", type=_real, nargs=3, default=list(EX3.A), metavar=("X", "Y", "Z"))
    e3.add_argument("--B", type=_real, nargs=3, default=list(EX3.B), metavar=("X", "Y", "Z"))
    e3.add_argument("--v-max", type=_positive, default=EX3.v_max, metavar="V")
    e3.add_argument("--a-max", type=_positive, default=EX3.a_max, metavar="A")
    e3.add_argument("--theta0-deg", type=_real, nargs=3, default=[round(x / DEG, 9) for x in EX3.theta0],
                    metavar=("T1", "T2", "T3"))  # fmt: skip
    e3.add_argument("--fraction", type=_fraction, default=EX3.fraction, metavar="F")
    e3.add_argument("--deadline-fraction-of-T", type=_fraction, default=EX3.deadline_fraction_of_T, metavar="R")
    for q in (e1, e2, e3):
        q.add_argument("--json", action="store_true", help="print one JSON object (SI units)")

    sub.add_parser("check", help="every stated value of the exam beside the computed one")

    var = sub.add_parser("variant", help="a practice variant of an exercise: its data and its solution")
    var.add_argument("exercise", choices=("ex1", "ex2", "ex3"))
    var.add_argument("--seed", type=_seed, default=0, metavar="N", help="variant number, an integer >= 0")
    var.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
    return p


def data_dict(data: Ex1Data | Ex2Data | Ex3Data) -> dict[str, Any]:
    """The data of an exercise as a JSON object (SI units, angles in rad)."""
    return _jsonable(dict(data.__dict__))


def _data_text(data: Ex1Data | Ex2Data | Ex3Data) -> str:
    if isinstance(data, Ex1Data):
        rows = [
            ("link lengths l1, l2", f"{data.l1:g}, {data.l2:g}", "m"),
            ("encoder pulses per turn", f"{data.pulses[0]}, {data.pulses[1]}", ""),
            ("counts per pulse (quadrature)", f"{data.quadrature}", ""),
            ("nominal configuration", ", ".join(f"{x / DEG:g}" for x in data.theta_hat), "deg"),
        ]
    elif isinstance(data, Ex2Data):
        rows = [
            ("range of joint 1", ", ".join(f"{x / DEG:g}" for x in data.q1_range), "deg"),
            ("range of joint 2", ", ".join(f"{x:g}" for x in data.q2_range), "m"),
            ("velocity limits", f"{data.V[0] / DEG:g} deg/s, {data.V[1]:g} m/s", ""),
        ]
    else:
        rows = [
            ("link lengths a2, a3", f"{data.a2:g}, {data.a3:g}", "m"),
            ("A", ", ".join(f"{x:g}" for x in data.A), "m"),
            ("B", ", ".join(f"{x:g}" for x in data.B), "m"),
            ("v_max, a_max", f"{data.v_max:g} m/s, {data.a_max:g} m/s^2", ""),
            ("initial configuration", ", ".join(f"{x / DEG:.4f}" for x in data.theta0), "deg"),
            ("requirement", f"|e| <= {data.fraction:g} |e(0)| from t = {data.deadline_fraction_of_T:g} T on", ""),
        ]
    return _table(rows)


def _solve(args: argparse.Namespace) -> dict[str, Any] | str:
    from .exercises import solve_ex1, solve_ex2, solve_ex3

    if args.exercise == "ex1":
        data1 = Ex1Data(args.l1, args.l2, tuple(args.pulses), tuple(x * DEG for x in args.theta_deg),
                        args.quadrature)  # fmt: skip
        res = solve_ex1(data1)
        return ex1_dict(res) if args.json else _ex1_text(res)
    if args.exercise == "ex2":
        lo, hi = args.q1_range_deg
        if not lo < hi or hi - lo > 360:
            _fail("--q1-range-deg", f"needs LO < HI and HI - LO <= 360, got {lo:g} {hi:g}")
        data2 = Ex2Data((lo * DEG, hi * DEG), tuple(args.q2_range), (args.v1_deg_s * DEG, args.v2))
        res2 = solve_ex2(data2, closed_form=False)
        return ex2_dict(res2) if args.json else _ex2_text(res2)
    data3 = Ex3Data(args.a2, args.a3, tuple(args.A), tuple(args.B), args.v_max, args.a_max,
                    tuple(x * DEG for x in args.theta0_deg), args.fraction, args.deadline_fraction_of_T)  # fmt: skip
    res3 = solve_ex3(data3)
    return ex3_dict(res3) if args.json else _ex3_text(res3)


def _variant(args: argparse.Namespace) -> int:
    from .variants import variant

    var = variant(args.exercise, args.seed)
    solution = {"ex1": ex1_dict, "ex2": ex2_dict, "ex3": ex3_dict}[args.exercise]
    text = {"ex1": _ex1_text, "ex2": _ex2_text, "ex3": _ex3_text}[args.exercise]
    if args.json:
        out = {"exercise": args.exercise, "seed": args.seed, "data": data_dict(var.data),
               "features": list(var.features), "solution": solution(var.result)}  # fmt: skip
        print(json.dumps(out))
    else:
        print(f"Exercise {args.exercise[-1]}, variant {args.seed}\n\nData\n{_data_text(var.data)}")
        print(f"\nSolution ({'; '.join(var.features)})\n{text(var.result)}")
    return 0


def _check() -> int:
    from .check import check_all

    rows = check_all()
    w = max(len(r.stated.label) for r in rows)
    lines = []
    for r in rows:
        stated = r.stated.printed() if hasattr(r.stated, "printed") else ("yes" if r.stated.value else "no")
        mark = "ok  " if r.ok else "DIFF"
        lines.append(
            f"{mark}  {r.stated.key:<24} {r.stated.label:<{w}}  stated {stated:<14} computed {r.computed_printed()}"
        )
    n_bad = sum(not r.ok for r in rows)
    lines.append(f"{len(rows) - n_bad} of {len(rows)} stated values and claims reproduced")
    print("\n".join(lines))
    return 1 if n_bad else 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``robotics-i`` and ``python -m robotics_i``."""
    from ._validate import InvalidParameterError

    args = _parser().parse_args(argv)
    if args.command == "check":
        return _check()
    if args.command == "variant":
        return _variant(args)
    try:
        out = _solve(args)
    except SingularConfigurationError as exc:
        sys.stderr.write(
            f"robotics-i: error: argument --theta0-deg: the controlled motion meets a singular configuration"
            f" ({exc}); choose another initial configuration or path\n"
        )
        return 2
    except InvalidParameterError as exc:  # the solvers' own checks, reported under the option's name
        option = _OPTION.get(exc.parameter, exc.parameter)
        sys.stderr.write(f"robotics-i: error: argument {option}: {str(exc)[len(exc.parameter) + 2 :]}\n")
        return 2
    except UnreachablePointError as exc:
        sys.stderr.write(f"robotics-i: error: {exc}\n")
        return 2
    print(json.dumps(out) if isinstance(out, dict) else out)
    return 0
