"""Every value and claim the exam states, beside the one computed by the package.

:func:`check_all` solves the three exercises with the exam's data and
returns one :class:`Comparison` per stated value and claim of
:mod:`robotics_i.exam`.  A value agrees when it is within half a unit of
its last printed digit and, where an exact value exists, within ``1e-9``
(relative) of it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from .exam import STATED, STATED_CLAIMS, StatedClaim, StatedValue
from .exercises import Ex1Result, Ex2Result, Ex3Result, solve_ex1, solve_ex2, solve_ex3
from .uncertainty import Corner

__all__ = [
    "Comparison",
    "Results",
    "answers",
    "check_all",
    "computed_claims",
    "computed_values",
    "ex1_values",
    "ex2_values",
    "ex3_values",
    "solve_all",
    "stated_answers",
]


@dataclass(frozen=True)
class Results:
    """The exam's three exercises solved with its own data."""

    ex1: Ex1Result
    ex2: Ex2Result
    ex3: Ex3Result


def solve_all() -> Results:
    """Solve the three exercises with the exam's data."""
    return Results(solve_ex1(), solve_ex2(), solve_ex3())


def _corner(r: Ex1Result, signs: tuple[int, int]) -> Corner:
    return next(c for c in r.uncertainty.corners if c.signs == signs)


def ex1_values(r: Ex1Result) -> dict[str, float]:
    """Computed counterparts (SI units) of the stated values of exercise 1, by key."""
    u = r.uncertainty
    c1, c2 = _corner(r, (1, 1)), _corner(r, (1, -1))
    out = {
        "ex1.p_hat.x": u.p_hat[0], "ex1.p_hat.y": u.p_hat[1],
        "ex1.dtheta.1": u.resolution[0], "ex1.dtheta.2": u.resolution[1],
        "ex1.J.11": u.J[0, 0], "ex1.J.12": u.J[0, 1], "ex1.J.21": u.J[1, 0], "ex1.J.22": u.J[1, 1],
        "ex1.dp1.x": c1.dp[0], "ex1.dp1.y": c1.dp[1], "ex1.dp2.x": c2.dp[0], "ex1.dp2.y": c2.dp[1],
        "ex1.norm1": c1.norm, "ex1.norm2": c2.norm, "ex1.max_norm": u.max_norm,
    }  # fmt: skip
    return {k: float(x) for k, x in out.items()}


def ex2_values(e2: Ex2Result) -> dict[str, float]:
    """Computed counterparts (SI units) of the stated values of exercise 2, by key."""
    out = {
        "ex2.A.x": e2.segment.A[0], "ex2.A.y": e2.segment.A[1],
        "ex2.B.x": e2.segment.B[0], "ex2.B.y": e2.segment.B[1], "ex2.L": e2.segment.length,
        "ex2.qA.1": e2.q_A[0], "ex2.qA.2": e2.q_A[1], "ex2.qE.1": e2.q_E[0], "ex2.qE.2": e2.q_E[1],
        "ex2.qB.1": e2.q_B[0], "ex2.qB.2": e2.q_B[1], "ex2.T": e2.timing.T,
        "ex2.min_speed": e2.min_path_speed,
    }  # fmt: skip
    return {k: float(x) for k, x in out.items()}


def ex3_values(e3: Ex3Result) -> dict[str, float]:
    """Computed counterparts (SI units) of the stated values of exercise 3, by key."""
    prof = e3.traj.profile
    k_y = e3.k_min[1]
    out = {
        "ex3.L": prof.L, "ex3.L_min_cruise": prof.v_max**2 / prof.a_max, "ex3.T": prof.T,
        "ex3.T_s": prof.T_s, "ex3.path_dist_z0": e3.path_dist_z0,
        "ex3.p0.x": e3.p0[0], "ex3.p0.y": e3.p0[1], "ex3.p0.z": e3.p0[2],
        "ex3.e0.x": e3.e0[0], "ex3.e0.y": e3.e0[1], "ex3.e0.z": e3.e0[2],
        "ex3.deadline": e3.deadline,
        "ex3.k_y": np.nan if k_y is None else k_y,
        "ex3.five_tau": np.nan if k_y is None else 5.0 / k_y,
    }  # fmt: skip
    return {k: float(x) for k, x in out.items()}


def computed_values(res: Results) -> dict[str, float]:
    """The computed counterpart (SI units) of every stated value, by key."""
    return {**ex1_values(res.ex1), **ex2_values(res.ex2), **ex3_values(res.ex3)}


def answers(result: Ex1Result | Ex2Result | Ex3Result) -> str:
    """One line per stated value of the exercise: its label and the computed value at the exam's precision.

    For a correct computation the text equals the exam's stated values, so a
    notebook cell printing it can be checked by nbval against stored output.

    Examples
    --------
    >>> print(answers(solve_ex1()).splitlines()[-1])
    max |dp| (worst case): 0.5054 mm
    """
    table = {Ex1Result: ex1_values, Ex2Result: ex2_values, Ex3Result: ex3_values}
    if type(result) not in table:
        raise TypeError(f"result: must be an Ex1Result, Ex2Result or Ex3Result, got {type(result).__name__}")
    values = table[type(result)](result)
    rows = [_judge(sv, values[sv.key]) for sv in STATED if sv.key in values]
    return "\n".join(f"{r.stated.label}: {r.computed_printed()}" for r in rows)


def stated_answers(exercise: str) -> str:
    """The text :func:`answers` prints for a correct computation: the exam's stated values of one exercise.

    Parameters
    ----------
    exercise : {"ex1", "ex2", "ex3"}

    Examples
    --------
    >>> print(stated_answers("ex3").splitlines()[-2])
    smallest gain k_y: 2.6209 1/s
    """
    if exercise not in ("ex1", "ex2", "ex3"):
        raise ValueError(f"exercise: must be 'ex1', 'ex2' or 'ex3', got {exercise!r}")
    return "\n".join(f"{sv.label}: {sv.printed()}" for sv in STATED if sv.key.startswith(exercise + "."))


def computed_claims(res: Results) -> dict[str, bool]:
    """The computed truth of every stated claim, by key."""
    u, e2, e3 = res.ex1.uncertainty, res.ex2, res.ex3
    run = e3.run
    t = e2.timing.sample(np.linspace(0.0, e2.timing.T, 2001))
    q2dot = np.abs(t.qdot[:, 1])
    a2, a3 = e3.arm.values[:2]
    reach_margin = min(run.reach.min() - abs(a2 - a3), (a2 + a3) - run.reach.max())
    scale = float(np.abs(e3.e0).max())
    p_y, pd_y = run.p[:, 1], run.p_d[:, 1]
    return {
        "ex1.worst_same_signs": len(set(u.worst.signs)) == 1,
        "ex2.AB_tangent": e2.segment.touch is not None,
        "ex2.joint1_saturated": bool(e2.timing.saturated_fraction[0] == 1.0),
        "ex2.q2dot_feasible": bool(e2.max_abs_qdot[1] <= e2.timing.V[1]),
        "ex2.q2dot_max_at_ends": bool(max(q2dot[0], q2dot[-1]) >= q2dot.max() * (1 - 1e-9)),
        "ex3.path_regular": bool(
            e3.path_dist_z0 > 0 and abs(a2 - a3) < e3.path_reach[0] and e3.path_reach[1] < a2 + a3
        ),
        "ex3.ex_ez_zero": bool(np.abs(run.e[:, [0, 2]]).max() <= 1e-8 * max(scale, 1.0)),
        "ex3.no_overshoot": bool(np.all(np.diff(p_y) >= 0) and np.all(p_y <= pd_y)),
        "ex3.run_regular": bool(np.abs(run.det_J).min() > 1e-6 and run.dist_z0.min() > 0 and reach_margin > 0),
        "ex3.all_joints_move": all(e3.joints_move),
    }


@dataclass(frozen=True)
class Comparison:
    """One stated value or claim beside the computed one.

    Attributes
    ----------
    stated : StatedValue or StatedClaim
    computed : float or bool
        In the printed unit, for values.
    ok : bool
    note : str
        How it was judged, e.g. ``"|diff| <= 5e-05, exact sqrt(3)"``.
    """

    stated: StatedValue | StatedClaim
    computed: float | bool
    ok: bool
    note: str

    def computed_printed(self) -> str:
        """The computed value at the printed precision (one more digit when it disagrees)."""
        if isinstance(self.stated, StatedClaim):
            return "yes" if self.computed else "no"
        d = self.stated.decimals + (0 if self.ok else 2)
        unit = f" {self.stated.unit}" if self.stated.unit else ""
        return f"{round(self.computed, d) + 0.0:.{d}f}{unit}"


def _judge(sv: StatedValue, computed_si: float) -> Comparison:
    x = computed_si * sv.si_factor
    ok = bool(np.isfinite(x) and abs(x - sv.value) <= sv.tolerance * (1 + 1e-12))
    note = f"|diff| <= {sv.tolerance:g}"
    if sv.exact is not None:
        exact = float(sp.sympify(sv.exact))
        ok = ok and abs(x - exact) <= 1e-9 * max(1.0, abs(exact))
        note += f", exact {sv.exact}"
    return Comparison(sv, x, ok, note)


def check_all(res: Results | None = None) -> list[Comparison]:
    """Compare every stated value and claim with the computation.

    Parameters
    ----------
    res : Results, optional
        Already solved exercises (solved here if omitted).

    Examples
    --------
    >>> rows = check_all()
    >>> all(r.ok for r in rows), len(rows) > 40
    (True, True)
    """
    res = solve_all() if res is None else res
    values = computed_values(res)
    claims = computed_claims(res)
    rows = [_judge(sv, values[sv.key]) for sv in STATED]
    rows += [Comparison(c, claims[c.key], claims[c.key] == c.value, "claim") for c in STATED_CLAIMS]
    return rows
