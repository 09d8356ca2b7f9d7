"""Every page of the built book weighs at most 3 MB with everything a browser loads for it.

Measured by ``benchmarks/page_weight.py`` (headless Chromium, no network). The two animations' frames,
embedded in their chapters' HTML, are left out of the budget for now: they are being replaced.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
LIMIT = 3_000_000


def _missing(reason: str):  # type: ignore[no-untyped-def]
    if os.environ.get("ROBOTICS_I_STRICT") == "1":
        pytest.fail(reason)
    pytest.skip(reason)


@pytest.fixture(scope="module")
def weights():
    if not (HTML / "book" / "index.html").exists():
        _missing("the book is not built (run `make book`)")
    if shutil.which("chromium") is None:
        _missing("Debian's chromium is not installed (`make browser-deps`)")
    cmd = [sys.executable, str(ROOT / "benchmarks" / "page_weight.py"), str(HTML), "--detail"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout)


def test_every_page_is_within_the_budget(weights):
    assert {"book/index.html", "book/ex3_control.html", "search.html"} <= set(weights)
    over = {p: (w["total"], w["animation_frames"]) for p, w in weights.items()}
    over = {p: tf for p, tf in over.items() if tf[0] - tf[1] > LIMIT}
    assert over == {}, f"pages over {LIMIT} bytes (total, of which animation frames): {over}"


def test_no_page_loads_the_icon_script_or_the_combined_mathjax(weights):
    for page, w in weights.items():
        assert "_static/scripts/fontawesome.js" not in w["files"], page
        assert "_static/mathjax/tex-chtml.js" not in w["files"], page
        assert "_static/mathjax/ui/menu.js" not in w["files"], page
