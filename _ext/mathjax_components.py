"""Load MathJax from its loader and the few components the book needs, not from ``tex-chtml.js``.

``sphinx-mathjax-offline`` copies MathJax 3 into ``_static/mathjax`` and, in its ``setup()``, sets
``mathjax_path = "mathjax/tex-chtml.js"``, which wins over ``_config.yml`` (Sphinx 7 resolves a value
set by an extension before the user's). That combined file (1.16 MB) bundles the right-click menu
(0.43 MB of it), which the book does not need. This extension, loaded after it, points ``mathjax_path``
at ``startup.js`` (the loader); ``mathjax3_config: {loader: {load: [...]}}`` in ``_config.yml`` then
names the components (TeX input with its default packages, among them ``autoload`` for ``\\cancel`` and
the like, CommonHTML output and its fonts, hidden MathML for screen readers).

Sphinx loads MathJax only on pages whose source has math; the practice pages have their formulas only in
cell outputs (HTML made by the package), so every page of the book is marked as having math.
"""

from __future__ import annotations

from typing import Any

from sphinx.application import Sphinx

MATHJAX_PATH = "mathjax/startup.js"


def _every_book_page_has_math(app: Sphinx, env: Any) -> None:
    math = env.get_domain("math")
    for docname in env.found_docs:
        if docname.startswith("book/"):
            math.data["has_equations"][docname] = True


def setup(app: Sphinx) -> dict:
    app.setup_extension("sphinx-mathjax-offline")  # so that this one runs after it, whatever the order
    app.config.mathjax_path = MATHJAX_PATH
    app.connect("env-updated", _every_book_page_has_math)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
