"""The generated numeric module is exactly what the current sympy expressions give."""

import importlib

import numpy as np
import pytest

from robotics_i import _codegen, _generated
from robotics_i._lambdify import FORMULAS, compiled


def test_generated_module_is_current():
    text = _codegen.generate()
    assert text == _codegen.TARGET.read_text(encoding="utf-8"), "run `python -m robotics_i._codegen`"


def test_every_registered_formula_is_generated():
    for m in _codegen.MODULES:
        importlib.import_module(f"robotics_i.{m}")
    assert set(FORMULAS) == set(_generated.FUNCTIONS)


@pytest.mark.parametrize("name", ["anthropomorphic_3r.J", "rp_line.dq", "trapezoid.profile", "planar_2r.dp"])
def test_generated_function_equals_a_fresh_lambdify(name):
    from robotics_i._lambdify import _batched, _entries, _lambdify, _shape

    builder, kind = FORMULAS[name]
    expr, args = builder()
    fresh = _batched(_lambdify(args, _entries(expr), kind), _shape(expr))
    rng = np.random.default_rng(0)
    vals = [rng.uniform(0.2, 1.5, 5) for _ in args]
    assert np.allclose(compiled(name)(*vals), fresh(*vals), rtol=1e-15, atol=1e-15)
