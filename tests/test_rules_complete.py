"""Every rule is complete: one record plus its `.glsl` helper files drive everything, so a rule
missing any part fails here (docs/compiler.md, "Adding a built-in").

The parts: the GLSL helper file and its `_dx` twin (for rules with a helper), the numpy
original, reference and derivative, a positive cost, the breakpoints of the original for every
sample of the other parameters, a row in docs/builtins.md, and — for a rule that replaces calls —
a site at a call of its built-in that the rewrite replaces by its own helper.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bandlimit.back.glsl.helper_library import helper_files
from bandlimit.front.glsl import parse_shader
from bandlimit.ir.builtins import BUILTINS
from bandlimit.rewrite.rules import RULES, Breaks, Rule
from bandlimit.rewrite.sites import find_sites

DOCS = Path(__file__).resolve().parents[1] / "docs" / "builtins.md"


def _missing(r: Rule) -> list[str]:
    """The parts of a rule that are missing or malformed (empty: complete)."""
    missing = []
    files = set(helper_files())
    if r.helper is not None:
        missing += [f"helper file {h}.glsl" for h in (r.helper, r.derivative_helper) if h not in files]
    for part in ("original", "reference", "derivative"):
        if not callable(getattr(r, part, None)):
            missing.append(f"numpy {part}")
    if not isinstance(r.cost, float) or not r.cost > 0.0:
        missing.append("cost")
    if not callable(r.breaks) or not all(isinstance(r.breaks(*s), Breaks) for s in r.samples):
        missing.append("breakpoints")
    if not any(line.startswith(f"| {r.name} |") for line in DOCS.read_text().splitlines()):
        missing.append("doc row in docs/builtins.md")
    plain = r.pattern.split("; ")[0]
    head = plain.split("(")[0]
    if head in BUILTINS and plain == f"{head}({', '.join(r.params)})" and r.call is None \
            and r.name != "mix":  # mix is linear: the rewrite composes through it unchanged
        missing.append(f"call match (the record replaces {plain} but matches no call)")
    return missing


@pytest.mark.parametrize("r", RULES, ids=lambda r: r.name)
def test_rule_has_every_part(r: Rule) -> None:
    assert _missing(r) == []


def _call_of(r: Rule) -> str:
    """A call of the rule's built-in that it matches: the smoothed argument varies, the others
    are its sample's values (or the constants the match requires)."""
    assert r.call is not None
    if getattr(r.call, "example", ""):  # a match with a condition of its own (idioms.py)
        return str(getattr(r.call, "example"))
    values = dict(r.call.consts)
    others = iter(r.samples[-1])  # (clamp: not the saturate sample (0, 1))
    arity = max([r.call.smooth, *r.call.uniform, *values, *(r.call.keep or ()), r.call.edge or 0]) + 1
    args = []
    for i in range(arity):
        if i == r.call.smooth:
            args.append("p.x * 3.0")
        elif i == r.call.edge:  # an edge may vary (min/max of two varying values: it must)
            args.append("p.y * 2.0")
        elif i in values:
            args.append(f"{values[i]:.1f}")
        else:
            args.append(f"{next(others, 0.5):.2f}")
    if r.call.same:  # dot(q, q): one node twice
        args = [args[0], args[0]]
    return f"{r.call.builtin}({', '.join(args)})"


@pytest.mark.parametrize("r", [r for r in RULES if r.call is not None and r.variant_of is None],
                         ids=lambda r: r.name)
def test_a_call_of_the_builtin_becomes_a_site_of_the_rule(r: Rule) -> None:
    from bandlimit.rewrite.options import RewriteOptions

    source = f"float shade(vec2 p) {{\n    return {_call_of(r)};\n}}\n"
    program = parse_shader(source, "t.glsl")
    sites = find_sites(program.result, program.input, RewriteOptions(), program.calls)
    assert [s.rule for s in sites] == [r.name], source
    assert sites[0].matched is not None and getattr(sites[0].matched, "rule") is r


def test_the_check_sees_a_missing_part(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The test above is not vacuous: a rule without its derivative helper, or a cost of 0, or
    without a doc row, is reported."""
    import dataclasses

    floor = next(r for r in RULES if r.name == "floor")
    assert _missing(floor) == []
    assert _missing(dataclasses.replace(floor, helper="bl_nonesuch")) == [
        "helper file bl_nonesuch.glsl", "helper file bl_nonesuch_dx.glsl"]
    assert _missing(dataclasses.replace(floor, cost=0.0)) == ["cost"]
    assert _missing(dataclasses.replace(floor, name="nonesuch")) == ["doc row in docs/builtins.md"]
    assert _missing(dataclasses.replace(floor, call=None)) == [
        "call match (the record replaces floor(x) but matches no call)"]
    assert np.isfinite(floor.reference(np.array([0.3]), 0.1)).all()
