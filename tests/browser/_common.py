"""What the browser, PDF and JupyterLab tests share: where the built book is, and what a missing tool means."""

from __future__ import annotations

import os
from pathlib import Path
from typing import NoReturn

import pytest

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
#: ``make test`` sets ROBOTICS_I_STRICT=1: a missing book, browser or library then fails instead of skipping.
REQUIRED = os.environ.get("ROBOTICS_I_STRICT") == "1"


def missing(reason: str) -> NoReturn:
    """Fail (under ``make test``) or skip (a plain ``pytest`` run) for a prerequisite that is not there."""
    if REQUIRED:
        pytest.fail(reason)
    pytest.skip(reason)
