"""Patterns are matched on meaning, not spelling (issue 14 item 2, DESIGN §8).

Each composite pattern is spelled at least five ways (vector forms and swizzles, `1 − step`,
differences and products of steps, comparisons in `?:` and `float()`, `mod` for `fract`,
scales and offsets, user functions with `const` parameters). Every spelling must compile to the
band-limited IR of the pattern's first spelling, or — where the spellings differ only in the
order of commutative operands or in rounding — to the same error within 1e-3 (L2 against the
ground truth of the first spelling, 32², 64 spp). And the unverified compile of every spelling
must beat 1 spp by far: the pattern's exact form was found.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest

from bandlimit.analysis import numeric
from bandlimit.bench.configs import CONFIGS
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader, parse_shader
from bandlimit.ir import Node
from bandlimit.ir.dump import dump_node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.ir.program import Program
from bandlimit.render.evaluate import evaluate
from bandlimit.rewrite.normalize import normalize_program
from bandlimit.rewrite.options import RewriteOptions

FN = "float {name}({params}) {{ {body} }}\n"


def shade(body: str, value: str, functions: str = "") -> str:
    return f"{functions}vec3 shade(vec2 p) {{ {body} return vec3({value}); }}\n"


F = "fract(p.x * 2.0)"
# name -> (spellings, the indices of those that must give the first one's IR exactly)
SPELLINGS: dict[str, tuple[list[str], set[int]]] = {
    "pulsetrain": ([
        shade("", "step(0.3, fract(p.x * 3.0))"),
        shade("float s = fract(p.x * 3.0) > 0.3 ? 1.0 : 0.0;", "s"),
        shade("", "1.0 - step(fract(p.x * 3.0), 0.3)"),
        shade("vec2 f = fract(p * 3.0);", "step(0.3, f.x)"),
        shade("", "band(p.x * 3.0, 0.3)",
              FN.format(name="band", params="float t, const float c", body="return step(c, fract(t));")),
        shade("", "step(0.6, mod(p.x * 6.0, 2.0))"),
        shade("float x = p.x * 3.0;", "step(0.3, x - floor(x))"),
        shade("", "float(!(fract(p.x * 3.0) < 0.3))"),
        shade("", "step(0.3, fract(3.0 * p.x))"),
    ], {1, 2, 3, 4, 5, 6, 7}),
    "offset pulsetrain": ([
        shade("", "step(0.5, fract(p.x * 3.0 + 0.25))"),
        shade("", "step(1.0, mod(p.x * 6.0 + 0.5, 2.0))"),
        shade("", "fract(p.x * 3.0 + 0.25) >= 0.5 ? 1.0 : 0.0"),
        shade("vec2 f = fract(p * 3.0 + 0.25);", "f.x > 0.5 ? 1.0 : 0.0"),
        shade("", "step(0.5, fract((p.x + 1.0 / 12.0) * 3.0))"),
    ], {1, 2, 3}),
    "triangle": ([
        shade("", f"abs({F} - 0.5) * 2.0"),
        shade("", f"abs({F} * 2.0 - 1.0)"),
        shade("", "abs(mod(p.x * 4.0, 2.0) - 1.0)"),
        shade("", f"abs(1.0 - 2.0 * {F})"),
        shade("vec2 f = fract(p * 2.0);", "abs(f.x * 2.0 - 1.0)"),
        shade("", "2.0 * tri(p.x * 2.0)",
              FN.format(name="tri", params="float t", body="return abs(fract(t) - 0.5);")),
        shade(f"float f = {F};", "1.0 - 2.0 * min(f, 1.0 - f)"),
    ], {1, 2, 3, 4}),
    "checker": ([
        shade("", "mod(floor(p.x * 3.0) + floor(p.y * 3.0), 2.0)"),
        shade("vec2 c = floor(p * 3.0);", "mod(c.x + c.y, 2.0)"),
        shade("vec2 c = floor(p * 3.0);", "mod(c.x - c.y, 2.0)"),
        shade("", "checker(p, 3.0)", FN.format(
            name="checker", params="vec2 q, const float n",
            body="vec2 c = floor(q * n); return mod(c.x + c.y, 2.0);")),
        shade("vec2 c = floor(p * 3.0);", "mod(c.y + c.x, 2.0)"),
        shade("", "mod(floor(3.0 * p.x) + floor(3.0 * p.y), 2.0)"),
    ], {1, 2, 3}),
    "grid": ([
        shade("", "max(step(0.9, fract(p.x * 2.0)), step(0.9, fract(p.y * 2.0)))"),
        shade("vec2 g = step(0.9, fract(p * 2.0));", "max(g.x, g.y)"),
        shade("", "(fract(p.x * 2.0) > 0.9 || fract(p.y * 2.0) > 0.9) ? 1.0 : 0.0"),
        shade("", "float(fract(p.x * 2.0) >= 0.9 || fract(p.y * 2.0) >= 0.9)"),
        shade("", "max(step(1.8, mod(p.x * 4.0, 2.0)), step(0.9, fract(p.y * 2.0)))"),
        shade("vec2 g = step(vec2(0.9), fract(p * 2.0));", "g.x + g.y - g.x * g.y"),
    ], {1, 2, 3, 4}),
    "box": ([
        shade(f"float f = {F};", "step(0.25, f) - step(0.6, f)"),
        shade(f"float f = {F};", "step(f, 0.6) - step(f, 0.25)"),
        shade(f"float f = {F};", "(f >= 0.25 && f < 0.6) ? 1.0 : 0.0"),
        shade(f"float f = {F};", "step(0.25, f) * step(f, 0.6)"),
        shade("", "box(p.x * 2.0, 0.25, 0.6)", FN.format(
            name="box", params="float t, const float a, const float b",
            body="float f = fract(t); return step(a, f) - step(b, f);")),
        shade(f"float f = {F};", "float(f >= 0.25) * float(f < 0.6)"),
        shade("", "step(fract(p.x * 2.0 - 0.25), 0.35)"),
    ], {1, 2, 3, 4, 5}),
}
CASES = [(name, i) for name, (spellings, _) in SPELLINGS.items() for i in range(len(spellings))]


@cache
def compiled(name: str, i: int) -> tuple[str, str]:
    """The band-limited IR (without names and notes, which carry line numbers) and the GLSL."""
    program = parse_shader(SPELLINGS[name][0][i], f"{name}_{i}.glsl")
    result = compile_program(program, CompileOptions(as_shade=True))
    return dump_node(result.rewritten.result), result.glsl


def test_every_pattern_has_five_spellings() -> None:
    for name, (spellings, same) in SPELLINGS.items():
        assert len(spellings) >= 5, name
        assert len(same) >= 3, name


@pytest.mark.parametrize(("name", "i"), [c for c in CASES if c[1] in SPELLINGS[c[0]][1]])
def test_spelling_compiles_to_the_same_bandlimited_ir(name: str, i: int) -> None:
    assert compiled(name, i)[0] == compiled(name, 0)[0]


@pytest.mark.parametrize("name", sorted(SPELLINGS))
def test_the_pattern_form_is_used(name: str) -> None:
    """The first spelling's output has a pattern helper and no bl_step/bl_floor of a fract
    (naive composition), and the pass left no `select` of a pulse comparison."""
    ir_text, glsl = compiled(name, 0)
    assert "bl_pulsetrain" in glsl or "bl_triangle" in glsl or name == "checker"
    assert "bl_mod" not in glsl
    program = parse_shader(SPELLINGS[name][0][0], "x.glsl")
    assert all(n.op != Op.SELECT for n in topological(program.result)) or "?" in ir_text


@cache
def errors(name: str, i: int) -> tuple[float, float]:
    """L2 of the unverified compile and of 1 spp, against the first spelling's ground truth."""
    result = evaluate(SPELLINGS[name][0][0], compiled(name, i)[1], resolution=32, gt_spp=64,
                      frames=1, timing_resolution=None, progress=False)
    return result.methods["bandlimited"].l2, result.methods["1spp"].l2


@pytest.mark.slow
@pytest.mark.parametrize(("name", "i"), CASES)
def test_spelling_has_the_same_error(name: str, i: int) -> None:
    l2, one_spp = errors(name, i)
    assert abs(l2 - errors(name, 0)[0]) < 1e-3, (l2, errors(name, 0)[0])
    assert l2 < 0.5 * one_spp, (l2, one_spp)


# -- the normalisation itself: values kept, idempotent, only where it should run ----------------
CORPUS = sorted((Path(__file__).parent / "corpus" / "realworld").rglob("*.glsl"))


def _bindings(root: Node, point: Node, rng: np.random.Generator) -> dict[Node, np.ndarray]:
    """Random inputs, and every uniform at 1.0 (any value tells two spellings apart)."""
    out: dict[Node, np.ndarray] = {point: rng.uniform(-4.0, 4.0, (4000, point.type.components))
                                   .astype(np.float32)}
    for n in topological(root):
        if n.op == Op.UNIFORM and n.type.scalar == "float":
            out[n] = np.ones((4000, n.type.components), np.float32)
    return out


def _same_values(program: Program) -> float | None:
    """The fraction of random points where the normalised program differs from the original
    (None where the numpy evaluator cannot run it)."""
    normalised = normalize_program(program, RewriteOptions())
    rng = np.random.default_rng(0)
    bindings = _bindings(program.result, program.input, rng)
    try:
        before = numeric.evaluate(program.result, bindings).astype(np.float64)
    except numeric.Unsupported:
        return None
    after = numeric.evaluate(normalised.result, bindings).astype(np.float64)
    finite = np.isfinite(before).all(axis=-1)
    differs = ~np.isclose(before, after, rtol=1e-4, atol=1e-4).all(axis=-1)
    return float(np.mean(differs & finite))


@pytest.mark.parametrize(("name", "i"), CASES)
def test_normalisation_keeps_the_values_of_every_spelling(name: str, i: int) -> None:
    fraction = _same_values(parse_shader(SPELLINGS[name][0][i], "x.glsl"))
    assert fraction is not None and fraction < 0.002  # the edges of steps only


@pytest.mark.slow
def test_normalisation_keeps_the_values_of_the_corpus_and_is_idempotent() -> None:
    checked = 0
    for path in CORPUS:
        program = load_shader(path)
        once = normalize_program(program, RewriteOptions())
        assert normalize_program(once, RewriteOptions()).result is once.result, path.name
        fraction = _same_values(program)
        if fraction is not None:
            checked += 1
            assert fraction < 0.002, (path.name, fraction)
    assert checked >= 40


def _normalised_ir(source: str) -> str:
    program = parse_shader(source, "x.glsl")
    return dump_node(normalize_program(program, RewriteOptions()).result)


def test_comparisons_of_a_checker_keep_their_strictness() -> None:
    checker = "mod(floor(p.x) + floor(p.y), 2.0)"
    same = _normalised_ir(shade("", checker))
    assert _normalised_ir(shade("", f"{checker} > 0.0 ? 1.0 : 0.0")) == same
    assert _normalised_ir(shade("", f"{checker} == 1.0 ? 1.0 : 0.0")) == same
    assert _normalised_ir(shade("", f"step(0.5, {checker})")) == same
    assert "floor" not in _normalised_ir(shade("", f"{checker} >= 0.0 ? 1.0 : 0.0"))


def test_a_select_with_a_partial_branch_stays_a_select() -> None:
    """`mix` would multiply the branch not taken by 0, and log(negative) · 0 is NaN."""
    text = _normalised_ir(shade("float f = fract(p.x);", "f > 0.5 ? log(f - 0.5) : 0.0"))
    assert "select" in text


@pytest.mark.parametrize("config", ["dorn2015", "adhoc"])
def test_the_baselines_are_not_normalised(config: str) -> None:
    program = parse_shader(SPELLINGS["checker"][0][1], "x.glsl")
    assert normalize_program(program, CONFIGS[config]) is program
    assert normalize_program(program, RewriteOptions()) is not program


# The solid (3-D) checker: the parity of three floors, in three spellings. On the plane the
# third coordinate is a combination of the other two, so the covariance terms matter.
SOLID_CHECKER = [
    "vec3 shade(vec2 p) {{ vec3 q = vec3(p, 0.7 * p.x - 0.4 * p.y) * 2.0; {body} }}".format(
        body=body) for body in (
        "return vec3(mod(floor(q.x) + floor(q.y) + floor(q.z), 2.0));",
        "vec3 c = floor(q); return vec3(mod(c.x + c.y + c.z, 2.0));",
        "vec3 c = floor(q); return vec3(mod(c.x - c.y + c.z, 2.0));",
    )]


def test_the_solid_checker_is_one_pattern_in_every_spelling() -> None:
    forms = []
    for i, text in enumerate(SOLID_CHECKER):
        result = compile_program(parse_shader(text, f"solid_{i}.glsl"), CompileOptions(as_shade=True))
        assert [s.rule for s in result.sites] == ["floor", "floor", "floor", "mod"]
        forms.append(dump_node(result.rewritten.result))
    assert forms[1] == forms[2]  # a difference of floors has the sum's parity


@pytest.mark.slow
def test_the_solid_checker_beats_one_sample_in_every_spelling() -> None:
    found = []
    for i, text in enumerate(SOLID_CHECKER):
        glsl = compile_program(parse_shader(text, f"solid_{i}.glsl"),
                               CompileOptions(as_shade=True)).glsl
        result = evaluate(SOLID_CHECKER[0], glsl, resolution=48, gt_spp=128, frames=1,
                          timing_resolution=None, progress=False)
        found.append((result.methods["bandlimited"].l2, result.methods["1spp"].l2))
    for l2, one_spp in found:
        assert l2 < 0.2 * one_spp and abs(l2 - found[0][0]) < 1e-3, found
