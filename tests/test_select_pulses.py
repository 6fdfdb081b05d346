"""Pulse trains behind selects and plateaus of a sawtooth (issue 16: Suite B bricks and the solid
wood on curved geometry).

A select whose condition compares a sawtooth (`mod(x, c)`, `fract(u)`, through `abs`, `sign`, a
`mod` of a `mod`, or a select of such) with a constant takes the pulse train's exact probability,
not the step of the sawtooth's band-limited mean; `x·sign(x)` is `abs(x)`; a rise times a later
fall of one value is their difference; and `smoothstep(a, b, fract(u))` has an exact form of its
own (`bl_smoothstep_fract`, checked against numerical convolution by the table-driven tests;
here against quadrature over the whole composite).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bandlimit.analysis import numeric
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.ir.dump import dump_node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.rewrite import originals as og
from bandlimit.rewrite import periodic_forms as pf
from bandlimit.rewrite.normalize import normalize_program
from bandlimit.rewrite.options import RewriteOptions

INPUTS = Path(__file__).parent / "inputs"
BRICKS = (Path(__file__).parents[1] / "src" / "bandlimit" / "shaders" / "suite_b"
          / "bricks.glsl").read_text()


def shade(body: str) -> str:
    return f"vec3 shade(vec2 p) {{ {body} }}\n"


def _normalised(source: str) -> str:
    return dump_node(normalize_program(parse_shader(source, "x.glsl"), RewriteOptions()).result)


def _differs(source: str) -> float:
    """The fraction of random points where normalisation changed the value."""
    program = parse_shader(source, "x.glsl")
    after = normalize_program(program, RewriteOptions())
    rng = np.random.default_rng(3)
    bindings = {program.input: rng.uniform(-40.0, 40.0, (4000, 2)).astype(np.float32)}
    before = numeric.evaluate(program.result, bindings).astype(np.float64)
    now = numeric.evaluate(after.result, bindings).astype(np.float64)
    return float(np.mean(~np.isclose(before, now, rtol=1e-4, atol=1e-4).all(axis=-1)))


SPELLINGS = [
    "float m = mod(p.x * 3.0, 5.0); return vec3(m * sign(m));",
    "float m = p.x * 3.0 - 7.0; return vec3(sign(m) * m);",
    "return vec3(abs(mod(p.x * 3.0, 5.0)), abs(fract(p.y)), 0.0);",
    "return vec3(0.5 - 0.5 * sign(5.0 - mod(p.y * 9.0, 10.0)));",
    "return vec3(sign(mod(p.y * 9.0, 10.0)));",
    "float f = fract(p.x * 2.0); "
    "return vec3(smoothstep(0.0, 0.12, f) * (1.0 - smoothstep(0.55, 0.7, f)));",
    "float f = fract(p.x * 2.0); "
    "return vec3((1.0 - smoothstep(0.55, 0.7, f)) * smoothstep(0.1, 0.3, f));",
    # sawtooths that sit on 0 over a region, where sign is 0, not 1 (fuzz seed 5093)
    "return vec3(sign(mod(min(10.0, p.x), 5.0)), sign(mod(0.0, 5.0)), 0.0);",
    "return vec3(sign(mod(floor(p.x) * 5.0, 5.0)));",
]


@pytest.mark.parametrize("body", SPELLINGS)
def test_normalisation_keeps_the_values(body: str) -> None:
    assert _differs(shade(body)) < 0.002  # the edges of steps only


@pytest.mark.parametrize("body", SPELLINGS)
def test_normalisation_is_idempotent(body: str) -> None:
    once = normalize_program(parse_shader(shade(body), "x.glsl"), RewriteOptions())
    assert normalize_program(once, RewriteOptions()).result is once.result


def test_the_spellings_become_their_canonical_forms() -> None:
    assert "sign" not in _normalised(shade(SPELLINGS[0]))
    assert "abs" in _normalised(shade(SPELLINGS[1]))
    assert "abs" not in _normalised(shade(SPELLINGS[2]))
    row = _normalised(shade(SPELLINGS[3]))
    assert "sign" not in row and "step" in row
    assert "sign" not in _normalised(shade(SPELLINGS[4]))  # sign of a mod: 1 almost everywhere
    plateau = _normalised(shade(SPELLINGS[5]))
    assert "mul" not in plateau.split("smoothstep")[-1]  # the product became a difference


def test_overlapping_ramps_stay_a_product() -> None:
    """S(0, 0.6)·(1 − S(0.4, 0.9)) is not their difference: both ramps move on [0.4, 0.6]."""
    body = ("float f = fract(p.x); "
            "return vec3(smoothstep(0.0, 0.6, f) * (1.0 - smoothstep(0.4, 0.9, f)));")
    assert "mul" in _normalised(shade(body)).split("smoothstep")[-1]


def _compiled(source: str) -> str:
    return compile_program(parse_shader(source, "x.glsl"), CompileOptions(as_shade=True)).glsl


def test_bricks_mortar_selects_are_pulse_trains() -> None:
    """Both mortar selects of Suite B bricks (rows: `0.5 >= |mod(y, 5)|`; joints: a select of
    `|mod(x, 20)|` and `mod(|mod(x, 20)| + 10, 20)` by `row == 1.0`) take pulse trains, and no
    step of a band-limited mod is left."""
    glsl = _compiled(BRICKS)
    body = glsl[glsl.index("vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)"):]
    assert body.count("bl_pulsetrain(") == 4
    assert "bl_step(" not in body and "bl_mod(" not in body


@pytest.mark.parametrize("geometry", ["plane", "hyperboloid"])
def test_bricks_beats_sixteen_samples_untuned(geometry: str, tmp_path: Path) -> None:
    """Suite B bricks, unverified and untuned, against a 256-spp truth (48², the training
    views): below 16 Gaussian samples. Before the pulse forms its mortar blurred into every
    brick (x·sign(x) took a footprint |x| + 1 times too wide) and vanished where the footprint
    reached the sawtooth's jump: 2 × 1 spp's L2 on the hyperboloid, 16 spp's 3 ×."""
    from bandlimit.render.evaluate import evaluate
    from bandlimit.render.groundtruth import GroundTruthCache
    from bandlimit.render.scene import scene_for

    result = evaluate(BRICKS, _compiled(BRICKS), resolution=48, gt_spp=256, frames=1,
                      timing_resolution=None, progress=False, scene=scene_for(geometry),
                      cache=GroundTruthCache(str(tmp_path)))
    assert result.methods["bandlimited"].l2 < 0.6 * result.methods["16spp"].l2, result.methods


@pytest.mark.parametrize(("a", "b"), [(0.0, 0.12), (0.55, 0.7), (0.3, 1.0)])
@pytest.mark.parametrize("w", [0.0, 0.02, 0.3, 0.7, 3.0])
def test_smoothstep_fract_matches_quadrature(a: float, b: float, w: float) -> None:
    x = np.linspace(-2.0, 2.0, 33) + 1e-3  # off the drops, where w = 0 is a jump
    u = np.linspace(-8.0, 8.0, 320001)
    pdf = np.exp(-0.5 * u * u) / np.sqrt(2.0 * np.pi)
    truth = np.array([np.trapezoid(og.smoothstep_fract(xx + w * u, a, b) * pdf, u) for xx in x])
    assert np.abs(pf.smoothstep_fract(x, a, b, w) - truth).max() < 1e-4


def test_solid_wood_takes_the_rise_form() -> None:
    glsl = _compiled((INPUTS / "solid_wood.glsl").read_text())
    body = glsl[glsl.index("vec3 shade_bl(vec3 p, vec3 dpdx, vec3 dpdy)"):]
    assert body.count("bl_smoothstep_fract(") == 2 and "bl_fract_moments" not in body


def test_solid_wood_beats_sixteen_samples_on_the_sphere(tmp_path: Path) -> None:
    """The unverified compile of the solid wood against a 256-spp truth on two sphere views
    (48²): below 16 Gaussian samples (before the rise form it was above them)."""
    from bandlimit.render.evaluate import evaluate
    from bandlimit.render.groundtruth import GroundTruthCache
    from bandlimit.render.scene import scene_for

    source = (INPUTS / "solid_wood.glsl").read_text()
    result = evaluate(source, _compiled(source), resolution=48, gt_spp=256, frames=1,
                      timing_resolution=None, progress=False, scene=scene_for("sphere"),
                      cache=GroundTruthCache(str(tmp_path)))
    assert result.methods["bandlimited"].l2 < 0.6 * result.methods["16spp"].l2, result.methods
    assert all(n.op != Op.SELECT for n in topological(parse_shader(source, "w.glsl").result))
