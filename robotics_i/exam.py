"""The exam of 9 January 2015: its data and every value and claim its solution states.

Source: Robotics I, written exam of 9 January 2015, text with solutions.

Data are stored in SI units and radians (angles given in degrees by the exam
are converted here, once).  Stated values are stored *as printed* (value,
unit, number of decimals) and name the quantity of the exercise's table
(:mod:`robotics_i.quantities`) they are a value of; :mod:`robotics_i.check`
compares them with the computation at half a unit of the last printed digit,
and with the exact value where the exam gives one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = [
    "EX1",
    "EX2",
    "EX2_EXACT",
    "EX3",
    "STATED",
    "STATED_CLAIMS",
    "Ex1Data",
    "Ex2Data",
    "Ex3Data",
    "StatedClaim",
    "StatedValue",
]

DEG = math.pi / 180.0


@dataclass(frozen=True)
class Ex1Data:
    """Exercise 1: planar 2R arm with incremental encoders.

    Attributes
    ----------
    l1, l2 : float
        Link lengths (m).
    pulses : tuple of int
        Encoder pulses per turn, one per joint (joints 1 and 2 of the exam's arm).
    theta_hat : tuple of float
        Nominal configuration (rad).
    quadrature : int
        Counts per pulse (the exam counts one per pulse).
    """

    l1: float = 0.1492
    l2: float = 0.1905
    pulses: tuple[int, ...] = (8192, 4096)
    theta_hat: tuple[float, ...] = (45.0 * DEG, -60.0 * DEG)
    quadrature: int = 1


@dataclass(frozen=True)
class Ex2Data:
    """Exercise 2: planar RP robot with joint ranges and velocity limits.

    Attributes
    ----------
    q1_range : tuple of float
        Range of the revolute joint (rad).
    q2_range : tuple of float
        Range of the prismatic joint (m).
    V : tuple of float
        Velocity limits ``(rad/s, m/s)``.
    """

    q1_range: tuple[float, float] = (0.0, 120.0 * DEG)
    q2_range: tuple[float, float] = (0.5, 1.0)
    V: tuple[float, float] = (40.0 * DEG, 1.5)


@dataclass(frozen=True)
class Ex3Data:
    """Exercise 3: 3R anthropomorphic arm under kinematic control.

    Attributes
    ----------
    a2, a3 : float
        DH link lengths (m); ``d1 = 0`` and ``alpha1 = pi/2`` (Tab. 1).
    A, B : tuple of float
        Start and goal of the straight rest-to-rest path (m).
    v_max, a_max : float
        Trapezoidal speed law bounds (m/s, m/s^2).
    theta0 : tuple of float
        Initial configuration (rad).
    fraction : float
        Required error reduction ``|e| <= fraction |e(0)|`` ...
    deadline_fraction_of_T : float
        ... from ``t = deadline_fraction_of_T * T`` on.
    """

    a2: float = 1.5
    a3: float = 1.0
    A: tuple[float, float, float] = (0.0, -2.0, 0.5)
    B: tuple[float, float, float] = (1.0, 0.0, 0.5)
    v_max: float = 0.5
    a_max: float = 5.0
    theta0: tuple[float, float, float] = (-math.pi / 2, 0.0, math.pi / 6)
    fraction: float = 0.05
    deadline_fraction_of_T: float = 0.25


EX1 = Ex1Data()
EX2 = Ex2Data()
EX3 = Ex3Data()

#: The exam's data of exercise 2 as exact numbers (sympy syntax, SI units and radians), for formulas shown
#: exactly: the floats of ``EX2`` are these, rounded.
EX2_EXACT: dict[str, tuple[str, str]] = {"q1_range": ("0", "2*pi/3"), "q2_range": ("1/2", "1"), "V": ("2*pi/9", "3/2")}


@dataclass(frozen=True)
class TextSlips:
    """Values that the solution's prose uses but that disagree with the exam's data (see the errata chapter).

    Attributes
    ----------
    V1_as_rad_s : float
        Exercise 2: the text switches joint 1 to "40 rad/s"; the datum is 40 deg/s.
    V2_in_text : float
        Exercise 2: the feasibility sentence checks against 0.5 m/s; the datum is 1.5 m/s.
    """

    V1_as_rad_s: float = 40.0
    V2_in_text: float = 0.5


SLIPS = TextSlips()


@dataclass(frozen=True)
class StatedValue:
    """A number the exam's solution states.

    Attributes
    ----------
    key : str
        ``"exercise.quantity"`` or ``"exercise.quantity.component"``: the quantity in the exercise's table
        (:mod:`robotics_i.quantities`), e.g. ``"ex1.max_norm_mm"`` or ``"ex1.p_hat.x"``.
    value : float
        As printed.
    unit : str
        Printed unit; it must be the unit the table shows the quantity in (checked), so that the
        conversion from SI lives in the table only.
    decimals : int
        Printed decimals; the tolerance is ``0.5 * 10**-decimals``.
    exact : str or None
        Exact value (sympy syntax, printed unit) where the exam gives or implies one.
    """

    key: str
    value: float
    unit: str
    decimals: int
    exact: str | None = None

    @property
    def tolerance(self) -> float:
        """Half a unit of the last printed digit."""
        return 0.5 * 10.0 ** (-self.decimals)

    def printed(self) -> str:
        """The value as the exam prints it, with its unit."""
        return f"{self.value:.{self.decimals}f}" + (f" {self.unit}" if self.unit else "")


@dataclass(frozen=True)
class StatedClaim:
    """A yes/no statement of the exam's solution, e.g. "no singularity is met", as a flag of a table."""

    key: str
    value: bool


STATED: tuple[StatedValue, ...] = (
    # exercise 1
    StatedValue("ex1.p_hat.x", 0.2895, "m", 4),
    StatedValue("ex1.p_hat.y", 0.0562, "m", 4),
    StatedValue("ex1.dtheta.1", 0.0008, "rad", 4, exact="2*pi/8192"),
    StatedValue("ex1.dtheta.2", 0.0015, "rad", 4, exact="2*pi/4096"),
    StatedValue("ex1.J.11", -0.0562, "m", 4),
    StatedValue("ex1.J.12", 0.0493, "m", 4),
    StatedValue("ex1.J.21", 0.2895, "m", 4),
    StatedValue("ex1.J.22", 0.1840, "m", 4),
    StatedValue("ex1.dp_same_signs_mm.x", 0.0325, "mm", 4),
    StatedValue("ex1.dp_same_signs_mm.y", 0.5043, "mm", 4),
    StatedValue("ex1.dp_opposite_signs_mm.x", -0.1187, "mm", 4),
    StatedValue("ex1.dp_opposite_signs_mm.y", -0.0602, "mm", 4),
    StatedValue("ex1.norm_same_signs_mm", 0.5054, "mm", 4),
    StatedValue("ex1.norm_opposite_signs_mm", 0.1331, "mm", 4),
    StatedValue("ex1.max_norm_mm", 0.5054, "mm", 4),
    # exercise 2
    StatedValue("ex2.A.x", 1.0, "m", 0, exact="1"),
    StatedValue("ex2.A.y", 0.0, "m", 0, exact="0"),
    StatedValue("ex2.B.x", -0.5, "m", 1, exact="-1/2"),
    StatedValue("ex2.B.y", 0.8660, "m", 4, exact="sqrt(3)/2"),
    StatedValue("ex2.L", 1.7321, "m", 4, exact="sqrt(3)"),
    StatedValue("ex2.q_A.1", 0.0, "deg", 0, exact="0"),
    StatedValue("ex2.q_A.2", 1.0, "m", 0, exact="1"),
    StatedValue("ex2.q_E.1", 60.0, "deg", 0, exact="60"),
    StatedValue("ex2.q_E.2", 0.5, "m", 1, exact="1/2"),
    StatedValue("ex2.q_B.1", 120.0, "deg", 0, exact="120"),
    StatedValue("ex2.q_B.2", 1.0, "m", 0, exact="1"),
    StatedValue("ex2.T", 3.0, "s", 0, exact="3"),
    StatedValue("ex2.min_path_speed", 0.35, "m/s", 2, exact="pi/9"),
    # exercise 3
    StatedValue("ex3.L", 2.2361, "m", 4, exact="sqrt(5)"),
    StatedValue("ex3.L_min_cruise", 0.05, "m", 2, exact="1/20"),
    StatedValue("ex3.T", 4.5721, "s", 4, exact="2*sqrt(5) + 1/10"),
    StatedValue("ex3.T_s", 0.1, "s", 1, exact="1/10"),
    StatedValue("ex3.path_min_dist_z0", 0.89, "m", 2, exact="2/sqrt(5)"),
    StatedValue("ex3.p0.x", 0.0, "m", 4, exact="0"),
    StatedValue("ex3.p0.y", -2.3660, "m", 4, exact="-3/2 - sqrt(3)/2"),
    StatedValue("ex3.p0.z", 0.5, "m", 1, exact="1/2"),
    StatedValue("ex3.e0.x", 0.0, "m", 0, exact="0"),
    StatedValue("ex3.e0.y", 0.3660, "m", 4, exact="sqrt(3)/2 - 1/2"),
    StatedValue("ex3.e0.z", 0.0, "m", 0, exact="0"),
    StatedValue("ex3.deadline", 1.1430, "s", 4),
    StatedValue("ex3.k_min.y", 2.6209, "1/s", 4),
    StatedValue("ex3.five_tau", 1.9, "s", 1),
)

STATED_CLAIMS: tuple[StatedClaim, ...] = (
    StatedClaim("ex1.worst_same_signs", True),
    StatedClaim("ex2.touches_inner_circle", True),
    StatedClaim("ex2.joint1_saturated_whole_path", True),
    StatedClaim("ex2.q2dot_within_limit", True),
    StatedClaim("ex2.q2dot_max_at_an_end", True),
    StatedClaim("ex3.error_stays_zero.x", True),
    StatedClaim("ex3.error_stays_zero.z", True),
    StatedClaim("ex3.error_keeps_sign.y", True),
    StatedClaim("ex3.meets_singularity", False),
    StatedClaim("ex3.all_joints_move", True),
)
