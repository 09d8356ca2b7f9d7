"""Shared test settings: hypothesis profiles and a time budget per call.

Locally each run draws new examples; under CI (``CI`` set) the draws are derandomised, so a CI run is
reproducible, and the example counts stay modest for a 2-core machine.

:func:`budget` bounds the wall time of one call so that a hang fails fast (it is a liveness check with a
generous limit, not a speed target: speed is measured by ``benchmarks/run.py``).
"""

from __future__ import annotations

import contextlib
import os
import signal
from collections.abc import Iterator

from hypothesis import HealthCheck, settings

common = {"max_examples": 60, "deadline": None, "suppress_health_check": [HealthCheck.too_slow]}
settings.register_profile("default", **common)
settings.register_profile("ci", derandomize=True, **common)
settings.load_profile("ci" if os.environ.get("CI") else "default")

#: Seconds one solver call may take before the test fails as a hang.
CALL_BUDGET = 20.0


class Hang(AssertionError):
    """A call exceeded its time budget."""


@contextlib.contextmanager
def budget(seconds: float = CALL_BUDGET) -> Iterator[None]:
    """Fail with :class:`Hang` if the block runs longer than ``seconds`` (SIGALRM, main thread)."""

    def alarm(signum, frame):  # type: ignore[no-untyped-def]
        raise Hang(f"the call did not return within {seconds:g} s")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
