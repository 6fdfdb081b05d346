"""The rule table's own consistency: records, helpers, signatures, and the compiler's names."""

from __future__ import annotations

import re

import numpy as np
import pytest

from bandlimit.back.glsl.helper_library import helper_files, helper_source
from bandlimit.rewrite.rules import DEFAULT_FRACT, RULES, RULES_BY_NAME, Rule, helpers, rule, rules_for_builtin


def test_names_are_unique_and_looked_up() -> None:
    assert len(RULES_BY_NAME) == len(RULES)
    assert rule("floor").helper == "bl_floor" and rule("floor").derivative_helper == "bl_floor_dx"
    with pytest.raises(KeyError, match="nonesuch"):
        rule("nonesuch")
    assert {r.name for r in rules_for_builtin("fract")} == {"fract", "fract_fourier", "fract_box", "fract_tent"}
    assert rule(DEFAULT_FRACT).helper == "bl_fract"


def test_table1_is_complete() -> None:
    table1 = {r.name for r in RULES if r.table1}
    assert table1 == {"x", "square", "fract", "fract_fourier", "fract_box", "fract_tent", "abs", "floor",
                      "ceil", "cos", "sin", "saturate", "step", "trunc"}


@pytest.mark.parametrize("r", RULES, ids=lambda r: r.name)
def test_record_is_consistent(r: Rule) -> None:
    assert 0 <= r.smooth_arg < r.arity
    assert all(p in r.params and p != r.params[r.smooth_arg] for p in r.uniform_params)
    assert all(len(s) == r.arity - 1 for s in r.samples)
    assert r.spacing in ("arg", "average", "product") and r.kernel in ("gaussian", "box", "tent")
    assert r.cost > 0.0
    assert r.exact == (r.kernel == "gaussian" and r.tolerance <= 1e-4)
    assert (r.variant_of == "fract") == (r.name in ("fract_fourier", "fract_box", "fract_tent"))
    x = np.linspace(-2.0, 2.0, 9)
    args = [x if i == r.smooth_arg else v for i, v in zip(range(r.arity), _fill(r))]
    assert r.reference(*args, 0.3).shape == x.shape and r.derivative(*args, 0.3).shape == x.shape
    assert r.original(*args).shape == x.shape


def _fill(r: Rule) -> list[float]:
    values = iter(r.samples[0])
    return [0.0 if i == r.smooth_arg else next(values) for i in range(r.arity)]


@pytest.mark.parametrize("r", [r for r in RULES if r.helper], ids=lambda r: r.name)
def test_helpers_exist_with_the_rule_signature(r: Rule) -> None:
    """`bl_NAME(params..., w)` and `bl_NAME_dx` with the same parameters, in GLSL order."""
    for name in (r.helper, r.derivative_helper):
        assert name in helper_files()
        src = helper_source([name])
        m = re.search(rf"^float {name}\(([^)]*)\)", src, re.M)
        assert m, name
        params = [p.split()[-1] for p in m.group(1).split(",")]
        assert params == [*r.params, "w"], f"{name}: {params}"


def test_helpers_lists_values_and_derivatives() -> None:
    names = helpers()
    assert "bl_floor" in names and "bl_floor_dx" in names and "bl_mix" not in names
    assert len(names) == len(set(names)) == 2 * sum(1 for r in RULES if r.helper)


def test_every_rule_the_compiler_calls_is_in_the_table() -> None:
    """The rewrite pass names helpers `bl_` + its rule names (and `bl_fract_VARIANT`)."""
    from bandlimit.rewrite.call_rules import CALL_RULES

    for call_rule in CALL_RULES:
        assert call_rule.rule in RULES_BY_NAME, call_rule.rule
    for pattern in ("pulsetrain", "triangle"):
        assert pattern in RULES_BY_NAME
