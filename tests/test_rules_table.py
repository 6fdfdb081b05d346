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
    assert {r.name for r in rules_for_builtin("fract")} == {"fract", "fract_fourier", "fract_box", "fract_tent",
                                                          "fract_cheap"}
    assert rule(DEFAULT_FRACT).helper == "bl_fract"
    assert [r.name for r in rules_for_builtin("clamp")] == ["saturate", "clamp"]  # first match wins


def test_table1_is_complete() -> None:
    table1 = {r.name for r in RULES if r.table1}
    assert table1 == {"x", "square", "fract", "fract_fourier", "fract_box", "fract_tent", "abs", "floor",
                      "ceil", "cos", "sin", "saturate", "step", "trunc"}


@pytest.mark.parametrize("r", RULES, ids=lambda r: r.name)
def test_record_is_consistent(r: Rule) -> None:
    assert 0 <= r.smooth_arg < r.arity
    assert all(len(s) == r.arity - 1 for s in r.samples)
    assert r.kernel in ("gaussian", "box", "tent", "periodic_box", "epanechnikov")
    assert r.cost > 0.0
    # exact rules convolve with the Gaussian to the reference tests' 1e-4; an approximation may
    # be as close (tanh's fit) but says so
    assert not r.exact or (r.kernel == "gaussian" and r.tolerance <= 1e-4)
    assert r.exact or r.kernel != "gaussian" or r.name in ("fract_fourier", "tanh", "powp", "sqrt",
                                                           "mix_weight")
    if r.call is not None:
        positions = [r.call.smooth, *r.call.uniform, *(i for i, _ in r.call.consts)]
        assert len(set(positions)) == len(positions), "an argument is smoothed and fixed at once"
        assert r.call.keep is None or len(r.call.keep) == r.arity
    assert (r.variant_of == "fract") == (r.name in ("fract_fourier", "fract_box", "fract_tent",
                                                    "fract_cheap"))
    # the cheap forms (the error–cost search's genes) are variants of the rule they replace
    assert (r.name.endswith("_cheap")) == (r.variant_of is not None
                                           and r.name == f"{r.variant_of}_cheap")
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


def test_every_helper_the_compiler_names_is_in_the_table() -> None:
    """The rewrite names helpers by rule (`bl_` + name, and `bl_fract_VARIANT`); patterns build
    the helpers of table records too (the checker records itself but builds pulse trains)."""
    from bandlimit.rewrite.patterns import PATTERNS

    for pattern in PATTERNS:
        assert pattern.builtin in RULES_BY_NAME
        assert pattern.name in RULES_BY_NAME or pattern.name == "checker"
    assert {"pulsetrain", "triangle"} <= set(RULES_BY_NAME)
