"""Sites carry their match; the analyses run once per compile; every stage dumps from them."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from bandlimit.compiler import CompileOptions, analyses_of, compile_program, dump_footprints
from bandlimit.front.glsl import parse_shader
from bandlimit.ir.program import Program
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.sites import past_hard_selects


def _program(body: str) -> Program:
    return parse_shader(f"float shade(vec2 p) {{\n    return {body};\n}}\n", "t.glsl")


def _blocks(dump: str) -> dict[str, str]:
    """The footprint dump's blocks by rule name (the first site of each rule)."""
    out: dict[str, str] = {}
    for block in dump.split("\n# site ")[1:]:
        head, _, body = block.partition("\n")
        out.setdefault(head.split(": ")[1].split(" ")[0], body)
    return out


@pytest.mark.parametrize("call", ["smoothstep(0.2, 0.8, X)", "min(0.5, X)", "max(X, 0.5)",
                                  "clamp(X, 0.1, 0.7)", "mod(X, 0.5)", "step(0.3, X)"])
@pytest.mark.parametrize("footprint", ["jacobian", "paper"])
def test_footprint_dump_shows_the_width_of_the_smoothed_argument(call: str, footprint: str) -> None:
    """The width printed for a site is that of the argument its helper smooths — `x` of
    `smoothstep(e0, e1, x)`, the varying side of `min(c, x)` — as for `floor(x)` of the same
    argument (it used to print the width of `args[0]`: the constant edge, or the constant)."""
    x = "p.x * 3.0 + p.y"
    options = RewriteOptions(footprint=footprint)  # type: ignore[arg-type]
    got = _blocks(dump_footprints(_program(call.replace("X", x)), options))
    want = _blocks(dump_footprints(_program(f"floor({x})"), options))["floor"]
    rule = call.split("(")[0]
    if rule == "step":  # w of x − edge, whose slope is x's
        want = _blocks(dump_footprints(_program(f"floor({x} - 0.3)"), options))["floor"]
    assert got[rule] == want
    assert "const 0 : float" not in got[rule].splitlines()[-1]


def test_a_call_site_carries_its_rule_and_pattern() -> None:
    from bandlimit.compiler import analyses_of
    from bandlimit.rewrite.rules import Matched, rule

    program = _program("step(fract(p.x * 4.0), 0.5) + min(0.25, p.y)")
    sites = analyses_of(program, RewriteOptions()).sites
    by_rule = {s.rule: s for s in sites}
    step, fract, low = by_rule["step"].matched, by_rule["fract"].matched, by_rule["min"].matched
    assert isinstance(step, Matched) and isinstance(fract, Matched) and isinstance(low, Matched)
    assert step.rule is rule("step") and low.rule is rule("min")
    assert step.pattern is not None and step.pattern.pattern.name == "pulsetrain"
    assert step.pattern.inner == (by_rule["fract"],) and fract.pattern is None
    assert low.smoothed is by_rule["min"].node.args[1]  # the varying side, not the constant
    assert low.helper_args(by_rule["min"].node.args) == tuple(reversed(by_rule["min"].node.args))


def _counting(monkeypatch: pytest.MonkeyPatch, modules: list[Any], name: str) -> list[int]:
    calls = [0]
    original: Callable[..., Any] = getattr(modules[0], name)

    def counted(*args: Any, **kwargs: Any) -> Any:
        calls[0] += 1
        return original(*args, **kwargs)

    for module in modules:
        if hasattr(module, name):
            monkeypatch.setattr(module, name, counted)
    return calls


def test_one_compile_runs_each_analysis_once(monkeypatch: pytest.MonkeyPatch) -> None:
    from bandlimit.analysis import candidates, dependence, exactness
    from bandlimit.rewrite import analyses, sites

    program = _program("step(fract(p.x * 4.0), 0.5) * sin(p.y * 3.0) + (p.x < p.y ? 1.0 : 0.0)")
    deps = _counting(monkeypatch, [dependence, candidates, exactness, sites, analyses],
                     "input_dependence")
    tables = _counting(monkeypatch, [sites, analyses], "site_table")
    for search_variant in (False, True):
        deps[0] = tables[0] = 0
        compile_program(program, CompileOptions(search_variant=search_variant))
        assert (deps[0], tables[0]) == (1, 1)


@pytest.mark.parametrize("stage", ["sites", "footprints", "ir", "bl-ir"])
def test_each_stage_dumps_from_the_bundle_the_rewrite_uses(stage: str) -> None:
    from bandlimit.compiler import dump
    from bandlimit.ir.dump import dump_node

    program = _program("step(fract(p.x * 4.0), 0.5) + smoothstep(0.0, 1.0, p.y)")
    options = CompileOptions()
    text = dump(program, options, stage)  # type: ignore[arg-type]
    result = compile_program(program, options)
    if stage == "sites":
        rows = text.splitlines()[1:]
        assert len(rows) == len(result.sites)
        assert [re.split(r"\s+", r)[2] for r in rows] == [s.rule for s in result.sites]
        assert "pattern=pulsetrain" in rows[1]
    elif stage == "footprints":
        assert text == dump_footprints(program, options.rewrite)
    elif stage == "ir":
        assert text == dump_node(program.result, program.names)
    else:
        rewritten = result.rewritten
        assert text == dump_node(rewritten.result, rewritten.names, rewritten.notes)
        assert "helper bl_pulsetrain" in text


def test_cli_compile_dump(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from bandlimit.cli import main

    shader = tmp_path / "s.glsl"
    shader.write_text("float shade(vec2 p) {\n    return smoothstep(0.2, 0.8, p.x);\n}\n")
    out = tmp_path / "s_bl.glsl"
    assert main(["compile", str(shader), "-o", str(out), "--dump", "sites"]) == 0
    printed = capsys.readouterr().out
    assert "1 candidate sites" in printed and "smoothstep" in printed
    assert out.exists()


def _site_rules(source: str) -> dict[int, str]:
    bundle = analyses_of(parse_shader(source, "t.glsl"), RewriteOptions())
    return {s.index: s.rule for s in bundle.sites}


HARD = """uniform float iTime;
vec3 shade(vec2 p) {
    return (abs(p.y) < 1.0 && iTime < 3.0) ? vec3(1.0) : vec3(floor(p.x));
}
"""


def test_a_site_behind_a_hard_comparison_is_left_alone() -> None:
    """`&&` with a uniform test makes the select hard (no select site): the `abs` under it would
    only move the edge (fuzz seed 715), so it is no site; the `floor` in a branch still is. With
    the uniform test gone the select is a site, and the `abs` in its condition is one too."""
    assert sorted(_site_rules(HARD).values()) == ["floor"]
    assert sorted(_site_rules(HARD.replace(" && iTime < 3.0", "")).values()) == [
        "abs", "floor", "select"]


def test_a_set_of_sites_drops_those_under_a_select_it_leaves_hard() -> None:
    bundle = analyses_of(parse_shader(HARD.replace(" && iTime < 3.0", ""), "t.glsl"),
                         RewriteOptions())
    index = {s.rule: s.index for s in bundle.sites}
    every = frozenset(index.values())
    assert past_hard_selects(bundle.root, bundle.sites, every) == every
    assert past_hard_selects(bundle.root, bundle.sites, every - {index["select"]}) == {
        index["floor"]}
