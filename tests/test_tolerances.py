"""Tolerances live in one place: no decision in the package compares against a small literal of its own."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from robotics_i import tolerances

PACKAGE = Path(tolerances.__file__).parent
SMALL = 1e-3  # a float literal below this in a comparison or a default is a tolerance


def small_literals(tree: ast.AST) -> list[tuple[int, float]]:
    """Small float literals inside comparisons and default arguments."""
    places: list[ast.AST] = [n for n in ast.walk(tree) if isinstance(n, ast.Compare)]
    for fn in ast.walk(tree):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            places += [d for d in fn.args.defaults + fn.args.kw_defaults if d is not None]
    constants = [c for p in places for c in ast.walk(p) if isinstance(c, ast.Constant)]
    return sorted({(c.lineno, c.value) for c in constants if isinstance(c.value, float) and 0 < abs(c.value) < SMALL})


@pytest.mark.parametrize("module", sorted(p.name for p in PACKAGE.glob("*.py") if p.name != "tolerances.py"))
def test_no_module_compares_against_a_tolerance_of_its_own(module):
    found = small_literals(ast.parse((PACKAGE / module).read_text(encoding="utf-8")))
    assert not found, f"{module}: name these in robotics_i/tolerances.py: {found}"


def test_the_scan_finds_a_literal_tolerance():
    src = "def f(x, tol=1e-9):\n    return abs(x) <= 1e-12 * (1 + 2e-16)\n"
    assert small_literals(ast.parse(src)) == [(1, 1e-9), (2, 2e-16), (2, 1e-12)]


def test_every_tolerance_is_exported_and_documented():
    source = (PACKAGE / "tolerances.py").read_text(encoding="utf-8").splitlines()
    names = [line.split(":")[0] for line in source if line[:1].isupper() and ":" in line.split("=")[0]]
    assert sorted(names) == sorted(tolerances.__all__)
    for name in names:
        i = next(k for k, line in enumerate(source) if line.startswith(name + ":"))
        assert source[i - 1].startswith("#:") or source[i - 2].startswith("#:"), f"{name} has no #: comment"
