"""Cross-checks against independent libraries (the ``crosscheck`` extra).

Skipped, with the reason, only when the extra is not installed; ``make test`` installs it from the lock
file and sets ``ROBOTICS_I_STRICT=1``, under which a missing library fails instead.
"""

import importlib.util
import os

import pytest

NEEDED = ("roboticstoolbox", "spatialmath", "toppra", "control")


def pytest_collection_modifyitems(config, items):
    missing = [m for m in NEEDED if importlib.util.find_spec(m) is None]
    if not missing:
        return
    reason = f"crosscheck extra not installed ({', '.join(missing)}): pip install -e .[crosscheck]"
    if os.environ.get("ROBOTICS_I_STRICT") == "1":  # make test / CI: everything must run
        raise pytest.UsageError(reason)
    for item in items:
        if "crosscheck" in str(item.fspath):
            item.add_marker(pytest.mark.skip(reason=reason))
