"""Per-cell functions (`analysis/cells.py`, `rewrite/cells.py`): a value that depends on the
input only through `floor(a)` becomes its kernel-weighted average over the neighbouring cells.
Checked against the renderer's ground truth (sampling of the Gaussian pixel filter)."""

from __future__ import annotations

import pytest

from bandlimit.analysis.cells import cell_functions, mean
from bandlimit.compiler import CompileOptions, analyses_of, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.render.evaluate import evaluate
from bandlimit.render.metrics import nonfinite_pixels
from bandlimit.rewrite.options import RewriteOptions

HASH = "float hash(vec2 c) { return fract(sin(dot(c, vec2(12.9898, 78.233))) * 43758.5453); }\n"
TILES = HASH + """vec3 shade(vec2 p) {
    vec2 cell = floor(p * 2.0);
    return vec3(hash(cell), hash(cell + 1.0), hash(cell + 2.0));
}
"""
STRIPES = HASH + "float shade(vec2 p) { return hash(vec2(floor(p.x * 3.0), 0.0)); }\n"
VALUE_NOISE = HASH + """float shade(vec2 p) {
    vec2 i = floor(p * 4.0);
    vec2 f = fract(p * 4.0);
    return mix(hash(i), hash(i + vec2(1.0, 0.0)), f.x);
}
"""
CHECKER = "float shade(vec2 p) { return mod(floor(p.x) + floor(p.y), 2.0); }\n"
THRESHOLD = HASH + "float shade(vec2 p) { return hash(vec2(float(p.x > 0.5), 0.0)); }\n"
CENTRES = HASH + """float shade(vec2 p) {
    vec2 q = p * 3.0;
    vec2 centre = floor(q) + vec2(hash(floor(q)), hash(floor(q) + 7.0));
    return step(length(q - centre), 0.3);
}
"""
GRADIENT = HASH + "float shade(vec2 p) { return hash(floor(p * 4.0)) * p.y; }\n"


def _cell_sites(source: str) -> list[str]:
    bundle = analyses_of(parse_shader(source, "t.glsl"), RewriteOptions())
    return [s.rule for s in bundle.sites if s.kind == "cell"]


def test_a_colour_per_tile_is_one_cell_site() -> None:
    """Also times a gradient in p.y: p.y is no position inside the cells of `p * 4.0`."""
    assert _cell_sites(TILES) == ["cell"]
    assert _cell_sites(STRIPES) == ["cell"]
    assert _cell_sites(GRADIENT) == ["cell"]


@pytest.mark.parametrize("source", [VALUE_NOISE, CENTRES, CHECKER, THRESHOLD],
                         ids=["interpolated-by-fract", "offset-from-a-centre", "checker-pattern",
                              "comparison-cell"])
def test_what_is_no_per_cell_function_is_left_to_other_rules(source: str) -> None:
    """Value noise's corners are interpolated by the position inside the cell, and a random
    centre is measured from it (their own average is not what is drawn); a checker keeps its
    exact pattern; a cell id made by a comparison is not a `floor` cell."""
    assert _cell_sites(source) == []


def test_the_mean_of_a_hash_over_random_cells() -> None:
    program = parse_shader(STRIPES, "t.glsl")
    bundle = analyses_of(program, RewriteOptions())
    assert bundle.structure is not None
    (fn,) = cell_functions(bundle.root, bundle.structure, set())
    m = mean(fn)
    assert m is not None and abs(m[0] - 0.5) < 0.03


@pytest.mark.slow
@pytest.mark.parametrize("source", [TILES, STRIPES], ids=["tiles", "stripes"])
def test_the_cell_average_matches_the_sampled_ground_truth(source: str) -> None:
    """Against the 2048-spp ground truth on the training views: well below 16 spp and 1 spp,
    and finite on every pixel (w → 0 in the magnified rows, w ≫ 1 cell near the horizon)."""
    compiled = compile_program(parse_shader(source, "t.glsl"), CompileOptions(as_shade=True))
    assert [s.rule for s in compiled.sites if s.chosen] == ["cell"]
    result = evaluate(source, compiled.glsl, frames=1, timing_resolution=None, progress=False,
                      keep_images=True)
    ours = result.methods["bandlimited"]
    assert ours.l2 < 0.7 * result.methods["16spp"].l2
    assert ours.l2 < 0.25 * result.methods["1spp"].l2
    assert nonfinite_pixels(list(result.images["bandlimited"])) == 0
