"""On paper: HTML printed to PDF by headless Chromium (through Playwright), formulas typeset offline.

Why this route: the book already renders in Chromium offline (its own MathJax, the tests' browser), so
printing that same rendering keeps every formula, figure and table as the reader sees them, with a print
style sheet that unfolds the solutions and hides the controls; Sphinx's LaTeX builder would need a TeX
distribution and would not run the pages' answer boxes and animations; Jupyter Book's ``pdfhtml``
downloads its own browser, which cannot work offline.  Page numbers come from Chromium's page footer,
the outline (bookmarks) from the headings.

:func:`print_pdf` prints one HTML file; :func:`mathjax_dir` finds the offline MathJax that the book
uses, for pages made outside the book (the exam sheets of ``robotics-i sheet``).
"""

from __future__ import annotations

import importlib.metadata
import shutil
from pathlib import Path

__all__ = ["PaperError", "chromium", "mathjax_dir", "print_pdf"]

FOOTER = (
    '<div style="width:100%;font-size:8pt;color:#555;text-align:center;font-family:sans-serif">'
    '<span class="title"></span> — <span class="pageNumber"></span> / <span class="totalPages"></span></div>'
)


class PaperError(RuntimeError):
    """Printing needs something this machine lacks (Chromium, Playwright); the message says what to install."""


def chromium() -> str:
    """The path of Debian's Chromium, or :class:`PaperError` saying how to install it."""
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        raise PaperError("printing to PDF needs Chromium: install it (Debian: apt-get install chromium)")
    return path


def mathjax_dir() -> Path:
    """The folder of MathJax 3 shipped by ``sphinx-mathjax-offline`` (the book's own), or :class:`PaperError`."""
    try:
        files = importlib.metadata.files("sphinx-mathjax-offline") or []
    except importlib.metadata.PackageNotFoundError:
        files = []
    for f in files:
        if f.name == "tex-chtml.js":
            return Path(str(f.locate())).parent
    raise PaperError("typesetting formulas offline needs MathJax: pip install sphinx-mathjax-offline")


def print_pdf(html: Path, pdf: Path, *, title: str = "", footer: bool = True, timeout_s: float = 60.0) -> None:
    """Print ``html`` to ``pdf`` (A4) with headless Chromium, after MathJax and the page's scripts are done.

    Every folded solution (``<details>``, the book's dropdowns) is opened first; no request leaves the
    machine (anything but ``file:`` URLs is refused).

    Raises
    ------
    PaperError
        If Chromium or Playwright is missing.
    """
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:  # pragma: no cover - playwright is in the test and book environments
        raise PaperError("printing to PDF needs Playwright: pip install playwright") from None
    exe = chromium()
    args = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync"]  # fmt: skip
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=exe, args=args)
        page = browser.new_page()
        page.route("**/*", lambda r: r.continue_() if r.request.url.startswith("file:") else r.abort())
        page.goto(Path(html).resolve().as_uri(), wait_until="load", timeout=timeout_s * 1000)
        page.wait_for_function(
            "() => !window.MathJax || !MathJax.startup || (MathJax.startup.promise && "
            "MathJax.startup.promise.then(() => true))",
            timeout=timeout_s * 1000,
        )
        page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
        page.evaluate(
            "() => { document.querySelectorAll('details').forEach(d => d.open = true);"
            " document.querySelectorAll('.toggle-hidden').forEach(e => e.classList.remove('toggle-hidden')); }"
        )
        page.emulate_media(media="print")
        page.wait_for_timeout(300)
        page.pdf(path=str(pdf), format="A4", print_background=True, outline=True, tagged=True,
                 display_header_footer=footer, header_template="<div></div>",
                 footer_template=FOOTER.replace('<span class="title"></span>', title) if title else FOOTER,
                 margin={"top": "16mm", "bottom": "18mm", "left": "15mm", "right": "15mm"})  # fmt: skip
        browser.close()
