"""Open every page of the built book in headless Chromium and report what a reader would see.

Run as ``python check_pages.py HTML_DIR OUT_JSON [SCREENSHOT_DIR]``, normally inside
``unshare -n`` (no network at all). Every request that is not a ``file:`` URL is also
aborted and recorded, so a page that depends on the network is caught either way.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from playwright.sync_api import sync_playwright

PAGES = [
    "book/index.html",
    "book/ex1_uncertainty.html",
    "book/ex2_rp_timing.html",
    "book/ex3_control.html",
    "book/errata.html",
    "book/variants_ex1.html",
    "book/variants_ex2.html",
    "book/variants_ex3.html",
    "book/api.html",
]
ARGS = [
    "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync",
]  # fmt: skip

MATH_STATE = """() => {
  const maths = [...document.querySelectorAll('.math')];
  const raw = maths.filter(m => !m.querySelector('mjx-container')).map(m => m.textContent.slice(0, 80));
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const leftover = [];
  while (walker.nextNode()) {
    const n = walker.currentNode;
    if (n.parentElement.closest('pre, code, script, style, mjx-container, .highlight')) continue;
    if (/\\\\\\(|\\\\\\[|\\$\\$|\\$\\\\[a-zA-Z]/.test(n.textContent)) leftover.push(n.textContent.trim().slice(0, 80));
  }
  return {n_math: maths.length, n_mjx: document.querySelectorAll('mjx-container').length, raw, leftover};
}"""


def main(html_dir: str, out: str, shots: str | None = None) -> None:
    root = Path(html_dir).resolve()
    report: dict[str, dict] = {}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)
        for rel in PAGES:
            page = browser.new_page(viewport={"width": 1200, "height": 1400})
            external: list[str] = []

            def route(r, external=external):  # type: ignore[no-untyped-def]
                if r.request.url.startswith("file:"):
                    r.continue_()
                else:
                    external.append(r.request.url)
                    r.abort()

            page.route("**/*", route)
            errors: list[str] = []
            page.on("pageerror", lambda e, errors=errors: errors.append(str(e)))
            page.goto((root / rel).as_uri(), wait_until="load")
            try:
                page.wait_for_function(
                    "document.querySelectorAll('.math').length === 0 || "
                    "document.querySelectorAll('mjx-container').length >= document.querySelectorAll('.math').length",
                    timeout=30000,
                )
            except Exception:  # reported below as raw math
                pass
            info = page.evaluate(MATH_STATE)
            info["images"] = page.eval_on_selector_all(
                "img", "els => els.map(e => [e.src.split('/').pop(), e.naturalWidth])"
            )
            info["figures"] = page.eval_on_selector_all("figure", "els => els.map(e => e.id)")
            drops = []
            for sol in page.query_selector_all(".solution.dropdown"):
                content = sol.query_selector("section") or sol.query_selector("p:not(.admonition-title)")
                before = content.is_visible()
                button = sol.query_selector(".toggle-button, button, .admonition-title")
                button.click()
                page.wait_for_timeout(300)
                drops.append({"hidden_before": not before, "shown_after": content.is_visible()})
            info["dropdowns"] = drops
            anims = []
            for anim in page.query_selector_all(".animation"):
                img = anim.query_selector("img")
                first = img.get_attribute("src")
                anim.query_selector("button[title='Next frame']").click()
                page.wait_for_timeout(200)
                anims.append({
                    "png": first.startswith("data:image/png;base64,"),
                    "n_buttons": len(anim.query_selector_all("button")),
                    "frame_changed": img.get_attribute("src") != first,
                    "slider_moved": anim.query_selector("input.anim-slider").input_value() != "0",
                })  # fmt: skip
            info["animations"] = anims
            info["image_bytes"] = sum(
                (root / Path(rel).parent / src).stat().st_size
                for src in page.eval_on_selector_all("img", "els => els.map(e => e.getAttribute('src'))")
                if src and not src.startswith("data:")
            )
            info["external_requests"] = external
            info["js_errors"] = errors
            info["bytes"] = (root / rel).stat().st_size
            if shots:
                Path(shots).mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(Path(shots) / (Path(rel).stem + ".png")), full_page=True)
            report[rel] = info
            page.close()
        browser.close()
    Path(out).write_text(json.dumps(report, indent=1))


if __name__ == "__main__":
    main(*sys.argv[1:])
