"""Input checks shared by every public function.

Each check raises :class:`InvalidParameterError` (a :class:`ValueError`) whose
message names the parameter and the allowed range, so that a caller, or the
command line, can report the problem in one line.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .tolerances import MAGNITUDE


class InvalidParameterError(ValueError):
    """A parameter is outside its allowed range.

    Attributes
    ----------
    parameter : str
        Name of the offending parameter, as the caller spelled it.
    """

    def __init__(self, parameter: str, message: str) -> None:
        super().__init__(f"{parameter}: {message}")
        self.parameter = parameter


def real(value: object, name: str) -> float:
    """Return ``value`` as a finite float, or raise naming ``name``."""
    if isinstance(value, bool):
        raise InvalidParameterError(name, f"must be a real number, got {value!r}")
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise InvalidParameterError(name, f"must be a real number, got {value!r}") from None
    except OverflowError:
        raise InvalidParameterError(name, "must be finite, got an integer too large for a float") from None
    if not math.isfinite(x):
        raise InvalidParameterError(name, f"must be finite, got {x!r}")
    return x


def positive(value: object, name: str) -> float:
    """A finite real number > 0."""
    x = real(value, name)
    if x <= 0.0:
        raise InvalidParameterError(name, f"must be > 0, got {x!r}")
    return x


def nonnegative(value: object, name: str) -> float:
    """A finite real number >= 0."""
    x = real(value, name)
    if x < 0.0:
        raise InvalidParameterError(name, f"must be >= 0, got {x!r}")
    return x


def in_open_interval(value: object, name: str, lo: float, hi: float) -> float:
    """A finite real number in the open interval (lo, hi)."""
    x = real(value, name)
    if not lo < x < hi:
        raise InvalidParameterError(name, f"must be in ({lo:g}, {hi:g}), got {x!r}")
    return x


def positive_int(value: object, name: str, maximum: int | None = None) -> int:
    """An integer >= 1 (and <= ``maximum`` if given); floats with an integer value are accepted.

    Python integers of any size are compared exactly, never converted to float first.
    """
    allowed = f"an integer from 1 to {maximum}" if maximum is not None else "an integer >= 1"
    if isinstance(value, bool):
        raise InvalidParameterError(name, f"must be {allowed}, got {value!r}")
    if isinstance(value, int | np.integer):
        n = int(value)
    else:
        try:
            x = float(value)  # type: ignore[arg-type]
        except (TypeError, ValueError, OverflowError):
            raise InvalidParameterError(name, f"must be {allowed}, got {value!r}") from None
        if not math.isfinite(x) or x != math.floor(x):
            raise InvalidParameterError(name, f"must be {allowed}, got {value!r}")
        n = int(x)
    if n < 1 or (maximum is not None and n > maximum):
        shown = repr(value) if len(repr(value)) <= 40 else f"a number of {len(str(n))} digits"
        raise InvalidParameterError(name, f"must be {allowed}, got {shown}")
    return n


def magnitude(value: object, name: str, unit: str) -> float:
    """A finite real number in the package's domain of magnitudes, :data:`~robotics_i.tolerances.MAGNITUDE`.

    Examples
    --------
    >>> magnitude(0.5, "v_max", "m/s")
    0.5
    >>> magnitude(1e-300, "v_max", "m/s")
    Traceback (most recent call last):
    ...
    robotics_i._validate.InvalidParameterError: v_max: must lie in [1e-100, 1e+100] m/s, got 1e-300
    """
    x = real(value, name)
    lo, hi = MAGNITUDE
    if not lo <= x <= hi:
        raise InvalidParameterError(name, f"must lie in [{lo:g}, {hi:g}] {unit}, got {x!r}")
    return x


def interval(lo: object, hi: object, name: str, *, lower: float | None = None) -> tuple[float, float]:
    """A closed interval ``[lo, hi]`` with ``lo < hi`` (and ``lo >= lower`` if given)."""
    a = real(lo, f"{name} (low end)")
    b = real(hi, f"{name} (high end)")
    if not a < b:
        raise InvalidParameterError(name, f"needs LO < HI, got [{a!r}, {b!r}]")
    if lower is not None and a < lower:
        raise InvalidParameterError(name, f"must lie in [{lower:g}, inf), got [{a!r}, {b!r}]")
    return a, b


def vector(value: ArrayLike, name: str, size: int) -> NDArray[np.float64]:
    """A finite 1-D float vector of the given size."""
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(name, f"must be {size} real numbers, got {value!r}") from None
    if v.shape != (size,):
        raise InvalidParameterError(name, f"must be {size} real numbers, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise InvalidParameterError(name, f"must be finite, got {v.tolist()!r}")
    return v


def batch(value: ArrayLike, name: str, size: int) -> NDArray[np.float64]:
    """A finite float array whose last axis has ``size`` entries (a batch of vectors)."""
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(name, f"must be an array of {size}-vectors, got {value!r}") from None
    if v.ndim == 0 or v.shape[-1] != size:
        raise InvalidParameterError(name, f"must have last axis of length {size}, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise InvalidParameterError(name, "must be finite (found NaN or inf)")
    return v


def samples(value: ArrayLike, name: str) -> NDArray[np.float64]:
    """A finite float array of any shape (time or path samples)."""
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(name, f"must be real numbers, got {value!r}") from None
    if not np.all(np.isfinite(v)):
        raise InvalidParameterError(name, "must be finite (found NaN or inf)")
    return v


def choice(value: object, name: str, allowed: Sequence[object]) -> object:
    """One of a fixed set of values."""
    if value not in allowed:
        shown = ", ".join(repr(a) for a in allowed)
        raise InvalidParameterError(name, f"must be one of {shown}, got {value!r}")
    return value
