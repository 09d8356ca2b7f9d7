"""Shared test settings: hypothesis profiles.

Locally each run draws new examples; under CI (``CI`` set) the draws are derandomised, so a CI run is
reproducible, and the example counts stay modest for a 2-core machine.
"""

import os

from hypothesis import HealthCheck, settings

common = {"max_examples": 60, "deadline": None, "suppress_health_check": [HealthCheck.too_slow]}
settings.register_profile("default", **common)
settings.register_profile("ci", derandomize=True, **common)
settings.load_profile("ci" if os.environ.get("CI") else "default")
