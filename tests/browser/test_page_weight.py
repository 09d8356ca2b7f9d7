"""Every page of the built book weighs at most 3 MB with everything a browser loads for it.

Measured by ``benchmarks/page_weight.py`` (headless Chromium, no network). The animations are drawn on a
canvas from the motion's samples (a few kilobytes); ``animation_frames`` (base64 PNG frames) must stay 0.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest
from _common import HTML, ROOT, missing

LIMIT = 3_000_000


@pytest.fixture(scope="module")
def weights():
    if not (HTML / "book" / "index.html").exists():
        missing("the book is not built (run `make book`)")
    if shutil.which("chromium") is None:
        missing("Debian's chromium is not installed (`make browser-deps`)")
    cmd = [sys.executable, str(ROOT / "benchmarks" / "page_weight.py"), str(HTML), "--detail"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout)


def test_every_page_is_within_the_budget(weights):
    assert {"book/index.html", "book/ex3_control.html", "search.html"} <= set(weights)
    over = {p: w["total"] for p, w in weights.items() if w["total"] > LIMIT}
    assert over == {}, f"pages over {LIMIT} bytes: {over}"
    assert all(w["animation_frames"] == 0 for w in weights.values())


def test_no_page_loads_the_icon_script_or_the_combined_mathjax(weights):
    for page, w in weights.items():
        assert "_static/scripts/fontawesome.js" not in w["files"], page
        assert "_static/mathjax/tex-chtml.js" not in w["files"], page
        assert "_static/mathjax/ui/menu.js" not in w["files"], page
