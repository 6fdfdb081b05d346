"""Thresholds of monotone maps and sinusoids (`rewrite/level_sets.py`), and white-noise hashes
of a continuous argument (`value_structure._white_noises`): the rewrites keep the values, the
compiled outputs beat one sample per pixel against sampled ground truth (docs/builtins.md,
"Level sets" and "White noise").

The shaders are ours, in the Book of Shaders' idioms (its stripes, `step(.5, 1. −
smoothstep(.3, 1., abs(sin(x·π))))`, and `random(st)` of the position), not its files.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from bandlimit.analysis import numeric
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.render.evaluate import evaluate
from bandlimit.rewrite.level_sets import smoothstep_inverse
from bandlimit.rewrite.normalize import normalize_program
from bandlimit.rewrite.options import RewriteOptions

PI = "3.14159265"


def shade(value: str, body: str = "") -> str:
    return f"vec3 shade(vec2 p) {{ {body} return vec3({value}); }}\n"


# thresholds that the pass rewrites (each must keep the values), in the idioms' spellings
SPELLINGS = [
    f"step(0.5, 1.0 - smoothstep(0.3, 1.0, abs(sin(p.x * 3.0 * {PI}))))",  # the stripes
    f"step(0.5, 1.0 - smoothstep(0.0, 1.0, abs(sin((p.y + cos(p.x * 3.0)) * {PI}))))",  # waves
    "step(0.2, sin(p.x * 4.0 + 1.0))",
    "step(sin(p.x * 4.0), -0.3)",
    "cos(p.x * 3.0 - p.y) > -0.6 ? 1.0 : 0.0",
    "float(abs(cos(p.y * 5.0)) < 0.25)",
    "step(0.7, clamp(p.x * 0.3, 0.0, 1.0) * 2.0)",
    "step(0.25, smoothstep(0.2, 0.9, sin(p.x * 2.0)))",
    "step(1.5, smoothstep(0.2, 0.9, p.x))",  # above the plateau: 0
    "step(-0.1, 1.0 - smoothstep(0.2, 0.9, p.x))",  # below: 1
    "step(0.3, smoothstep(0.2, 0.9, fract(p.x * 2.0)))",  # a pulse train after the preimage
    "smoothstep(0.4, 0.41, fract(fract(p.x * 3.0) + 1.0))",  # a tile of a tile: one fract
]

# the Book of Shaders' box in a tile: narrow smoothstep edges (a step at the ramp's middle,
# which the value check allows: they differ on 0.1% of each period at most)
BOX = """vec2 f = fract(p * 3.0); vec2 s = vec2(0.5) - vec2(0.5, 0.3) * 0.5;
         vec2 uv = smoothstep(s, s + vec2(0.001), f) * smoothstep(s, s + vec2(0.001), 1.0 - f);"""
BOXES = [
    (shade("uv.x * uv.y", BOX), 1),
    (shade("b.x * b.y", "vec2 f = fract(p * 3.0); vec2 m = vec2(0.2, 0.05);"
           " vec2 b = step(m, f) * step(m, 1.0 - f);"), 1),
]


def _bindings(root: Node, point: Node) -> dict[Node, np.ndarray]:
    rng = np.random.default_rng(1)
    return {point: rng.uniform(-4.0, 4.0, (20000, point.type.components)).astype(np.float32)}


def _differing(source: str) -> tuple[float, Node, Node]:
    """The fraction of random points where the normalised shader differs from the original,
    and both results."""
    program = parse_shader(source, "x.glsl")
    normalised = normalize_program(program, RewriteOptions())
    bindings = _bindings(program.result, program.input)
    before = numeric.evaluate(program.result, bindings).astype(np.float64)
    after = numeric.evaluate(normalised.result, bindings).astype(np.float64)
    differs = ~np.isclose(before, after, rtol=1e-4, atol=1e-4).all(axis=-1)
    return float(np.mean(differs)), program.result, normalised.result


def _calls(root: Node) -> set[str]:
    return {str(n.attr) for n in topological(root) if n.op == Op.CALL}


@pytest.mark.parametrize("value", SPELLINGS)
def test_the_rewrite_keeps_the_values(value: str) -> None:
    fraction, before, after = _differing(shade(value))
    assert after is not before  # the pass rewrote it
    assert fraction < 0.002, fraction  # the edges of steps only (float32 rounding there)


@pytest.mark.parametrize("value", SPELLINGS[:6])
def test_a_threshold_of_a_sinusoid_is_a_pulse_train(value: str) -> None:
    _, _, after = _differing(shade(value))
    calls = _calls(after)
    assert {"step", "fract"} <= calls and not calls & {"smoothstep", "abs", "sin"}, calls
    assert "cos" not in calls or "cos(p.x * 3.0))" in value  # the wave's displacement stays


@pytest.mark.parametrize(("source", "trains"), BOXES)
def test_a_box_in_a_tile_is_one_vector_pulse_train(source: str, trains: int) -> None:
    fraction, _, after = _differing(source)
    assert fraction < 0.002, fraction
    calls = [n for n in topological(after) if n.op == Op.CALL]
    assert sum(n.attr == "step" for n in calls) == trains and not any(
        n.attr == "smoothstep" for n in calls)


def test_the_box_beats_one_sample_per_pixel() -> None:
    """Composed over the smoothed `fract`, the box was 1 wherever the footprint spans many
    tiles (its area is 15% of a tile); as one pulse train of each component it is exact (32²,
    64 spp: 0.062 against 1 spp's 0.436 and 16 spp's 0.137 when written)."""
    l2, one_spp, rules = _errors(BOXES[0][0])
    assert "step" in rules and "smoothstep" not in rules
    assert l2 < 0.3 * one_spp, (l2, one_spp)


def test_a_fract_of_a_fract_is_one_fract() -> None:
    _, _, after = _differing(shade(SPELLINGS[-1]))
    assert sum(n.op == Op.CALL and n.attr == "fract" for n in topological(after)) == 1


def test_saturated_thresholds_are_constants() -> None:
    for value, constant in ((SPELLINGS[8], 0.0), (SPELLINGS[9], 1.0)):
        _, _, after = _differing(shade(value))
        assert all(n.op != Op.CALL for n in topological(after)), value
        assert f"{constant}" in str(after.attr) or any(
            n.op == Op.CONST and n.attr[0] == constant for n in topological(after))


def test_smoothstep_inverse() -> None:
    v = np.concatenate([np.linspace(0.0, 1.0, 1001), [1e-9, 1.0 - 1e-9]])
    t = np.array([smoothstep_inverse(float(x)) for x in v])
    assert np.all((t >= 0.0) & (t <= 1.0))
    assert np.max(np.abs(3.0 * t * t - 2.0 * t**3 - v)) < 1e-12
    assert smoothstep_inverse(0.5) == pytest.approx(0.5, abs=1e-15)
    assert math.isclose(smoothstep_inverse(0.0), 0.0, abs_tol=1e-15)
    assert math.isclose(smoothstep_inverse(1.0), 1.0, abs_tol=1e-15)


def _errors(source: str) -> tuple[float, float, list[str]]:
    """(L2 of the unverified compile, L2 of 1 spp) against a sampled ground truth (32², 64 spp),
    and the sites' rules."""
    result = compile_program(parse_shader(source, "x.glsl"), CompileOptions(as_shade=True))
    scored = evaluate(source, result.glsl, resolution=32, gt_spp=64, frames=1,
                      timing_resolution=None, progress=False)
    return (scored.methods["bandlimited"].l2, scored.methods["1spp"].l2,
            [s.rule for s in result.sites])


def test_the_stripes_beat_one_sample_per_pixel() -> None:
    """Frozen before (a step of a plateaued value: no site); now one exact pulse train."""
    l2, one_spp, rules = _errors(shade(SPELLINGS[0]))
    assert rules == ["fract", "step"]
    assert l2 < 0.2 * one_spp, (l2, one_spp)


RANDOM = "fract(sin(dot(q, vec2(12.9898, 78.233))) * 43758.5453123)"


def test_white_noise_of_the_position_is_its_mean() -> None:
    """A hash of the position itself is white noise: its `fract` is a site whose Gaussian
    average is ½ at every pixel (the footprint of `x·43758` spans thousands of periods), far
    better than one sample; the hash of a cell id stays a per-cell value (a `cell` site)."""
    l2, one_spp, rules = _errors(shade(RANDOM, "vec2 q = p * 0.2;"))
    assert rules == ["fract"]
    assert l2 < 0.2 * one_spp, (l2, one_spp)
    program = parse_shader(shade(RANDOM, "vec2 q = floor(p * 4.0);"), "cells.glsl")
    sites = compile_program(program, CompileOptions(as_shade=True)).sites
    assert [s.rule for s in sites] == ["cell"]
