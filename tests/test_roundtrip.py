"""parse → IR → GLSL → parse over the valid corpus: the same IR comes back, the emitted GLSL
validates in both dialects, and it renders the same image as the original on llvmpipe.

The original is rendered from its own text (`wrap_user_source`), so our IR never touches it;
the emitted shader in its own entry form and in the renderer's `shade(vec2 p)` form must match
it to 1e-4 at every pixel of a 256×256 image.
"""

from __future__ import annotations

import functools
from collections.abc import Iterator
from pathlib import Path

import moderngl
import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.back.glsl import EmitOptions, emit_program, emitted_errors, standalone
from bandlimit.front.glsl import parse_shader, wrap_user_source
from bandlimit.ir.program import Program

CORPUS_DIR = Path(__file__).resolve().parent / "corpus" / "valid"
CORPUS = sorted(CORPUS_DIR.glob("*.glsl"))
SIZE = 256
TOLERANCE = 1e-4
UNIFORMS: dict[str, float | tuple[float, ...]] = {
    "iTime": 1.3, "iResolution": (256.0, 256.0, 1.0), "iMouse": (100.0, 80.0, 0.0, 0.0),
    "u_time": 1.3, "u_resolution": (256.0, 256.0), "u_scale": 3.0, "u_tint": (0.9, 0.6, 0.3),
}
# Corpus shaders that expose bugs elsewhere (front end, IR): name → reason. Strict xfails, so
# a fix turns them into failures until they are removed from here.
KNOWN_BUGS: dict[str, str] = {}


def corpus_params() -> list[object]:
    return [pytest.param(path, id=path.stem, marks=(
        [pytest.mark.xfail(strict=True, reason=KNOWN_BUGS[path.stem])] if path.stem in KNOWN_BUGS else []))
        for path in CORPUS]


@functools.cache
def parsed(path: Path) -> Program:
    """The corpus file's program, parsed once per test session (programs are immutable)."""
    return parse_shader(path.read_text(), str(path))


def coordinate(program: Program) -> str:
    """`shade` patterns get several periods (p in [0, 8]); pixel-space shaders get pixels."""
    return "gl_FragCoord.xy / 32.0" if program.entry.kind == "shade" else "gl_FragCoord.xy"


def test_corpus_is_large_and_documented() -> None:
    assert len(CORPUS) >= 30
    kinds = set()
    for path in CORPUS:
        lines = [ln for ln in path.read_text().splitlines() if not ln.startswith("#version")]
        assert lines[0].startswith(f"// {path.stem}:"), f"{path.name} must say what it exercises"
        kinds.add(parsed(path).entry.kind)
    assert kinds == {"shade", "mainImage", "main"}


def _same_entry(a: ir.Entry, b: ir.Entry) -> bool:
    if a.out_name == "gl_FragColor":  # no gl_FragColor in 3.30 core / ES 3.00: a declared out
        b = ir.Entry(b.kind, b.name, b.param, b.result_type, a.out_name)
    return a == b


@pytest.mark.parametrize("target", ["glsl330", "es300"])
@pytest.mark.parametrize("path", corpus_params())
def test_emitted_glsl_parses_back_to_the_same_ir(path: Path, target: str) -> None:
    program = parsed(path)
    ir.verify(program)
    text = emit_program(program, EmitOptions(target))  # type: ignore[arg-type]
    again = parse_shader(text, f"{path.stem}.emitted.glsl")
    assert again.result is program.result, text
    assert again.input is program.input
    assert _same_entry(program.entry, again.entry)
    assert again.uniforms == program.uniforms


@pytest.mark.parametrize("path", corpus_params())
def test_emitted_glsl_validates_in_both_dialects(path: Path) -> None:
    program = parsed(path)
    for target in ("glsl330", "es300"):
        for kind in (None, "shade"):
            options = EmitOptions(target, kind)  # type: ignore[arg-type]
            text = emit_program(program, options)
            assert emitted_errors(text, program, options) == [], standalone(text, program, options)


@pytest.fixture(scope="module")
def bound_texture() -> Iterator[moderngl.Texture]:
    """A deterministic 64×64 RGBA float texture on unit 0, where every sampler uniform points."""
    from bandlimit.render.context import gl_context

    rng = np.random.default_rng(20150901)
    texels = rng.random((64, 64, 4)).astype("f4")
    tex = gl_context().texture((64, 64), 4, texels.tobytes(), dtype="f4")
    tex.repeat_x = tex.repeat_y = True
    yield tex
    tex.release()


def _render(source: str, texture: moderngl.Texture) -> np.ndarray:
    from bandlimit.render.quad import render_fragment

    texture.use(0)
    return render_fragment(source, SIZE, SIZE, UNIFORMS)


def _max_difference(a: np.ndarray, b: np.ndarray) -> float:
    both_nan = np.isnan(a) & np.isnan(b)
    diff = np.where(both_nan, 0.0, np.abs(a.astype(np.float64) - b))
    return float(np.nan_to_num(diff, nan=np.inf).max())


@pytest.mark.parametrize("path", corpus_params())
def test_emitted_glsl_renders_like_the_input(path: Path, bound_texture: moderngl.Texture) -> None:
    text = path.read_text()
    program = parsed(path)
    for u in program.uniforms:
        assert u.type == ir.SAMPLER2D or u.name in UNIFORMS, f"no test value for uniform {u.name}"
    coord = coordinate(program)
    original = _render(wrap_user_source(text, program.entry, coord_expr=coord, target="glsl330"),
                       bound_texture)
    assert float(original[..., :3].std()) > 0.02, "a flat image would prove nothing"
    for options in (EmitOptions(), EmitOptions(as_kind="shade")):
        emitted = standalone(emit_program(program, options), program, options, coord=coord)
        image = _render(emitted, bound_texture)
        assert _max_difference(original, image) <= TOLERANCE, (options, emitted)


# ---- random expressions: precedence and literals survive the front end ------------------------

_BINARY = ("add", "sub", "mul", "div")
_CALLS = ("sin", "floor", "fract", "abs", "exp2")


def _random_expression(rng: np.random.Generator, p: ir.Node, t: ir.Node, depth: int) -> ir.Node:
    if depth == 0 or rng.random() < 0.15:
        leaf = int(rng.integers(0, 4))
        if leaf == 0:
            return ir.component(p, int(rng.integers(0, 2)))
        if leaf == 1:
            return t
        scale = float(10.0 ** rng.integers(-9, 9))
        return ir.fconst(float(rng.standard_normal()) * scale)
    kind = rng.random()
    sub = lambda: _random_expression(rng, p, t, depth - 1)  # noqa: E731
    if kind < 0.55:
        return ir.binary(_BINARY[int(rng.integers(0, 4))], sub(), sub())
    if kind < 0.7:
        return ir.neg(sub())
    if kind < 0.85:
        return ir.call(_CALLS[int(rng.integers(0, len(_CALLS)))], [sub()])
    cond = ir.binary(("lt", "ge")[int(rng.integers(0, 2))], sub(), sub())
    return ir.select(cond, sub(), sub())


def test_random_expressions_round_trip_through_the_front_end() -> None:
    rng = np.random.default_rng(11)
    p = ir.input_("p", ir.VEC2)
    t = ir.uniform("u_t", ir.FLOAT)
    for _ in range(16):  # four expressions per shader: each parse costs a glslang run
        parts = [_random_expression(rng, p, t, 5) for _ in range(4)]
        value = ir.construct(ir.VEC4, parts)
        assert sum(part.op != "const" for part in parts) >= 2
        program = Program(ir.Entry("shade", "shade", "p", ir.VEC4), p, value,
                          (ir.Uniform("u_t", ir.FLOAT),))
        text = emit_program(program)
        again = parse_shader(text, "random.glsl")
        assert again.result is value, text
