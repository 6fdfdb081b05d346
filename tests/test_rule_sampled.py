"""The sampled rule (`rewrite/sampled.py`, issue 14 item 5): the residue with no closed form —
a Voronoi min-distance loop, a per-cell hash value — averaged at k stratified offsets inside
its footprint.

The k-sample estimate converges to the sampling reference (the sub-expression averaged over
thousands of Gaussian offsets) as k grows; the sites are found where they should be and
nowhere else, numbered after every other site, and off by default; emitted shaders validate;
the output costs less than 16 samples of the whole shader; and a render is closer to the
ground truth than the aliased original.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.analysis.numeric import evaluate
from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, analyses_of, compile_program
from bandlimit.defaults import GROUND_TRUTH_SEED, SIGMA
from bandlimit.front.glsl import parse_shader
from bandlimit.glslang import errors
from bandlimit.ir import Node, Program
from bandlimit.render.cost import cost_report
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import score
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.sampled import MAX_SAMPLES, MIN_SAMPLES, check_samples, offsets, sampled_mean
from bandlimit.search.residue import GAIN, MIN_GAIN, better_pass, sampled_options
from bandlimit.search.verify import VerifyOptions, verified_compile
from test_compile_corpus import standalone

HASH = """
vec2 h2(vec2 c) {
    return fract(sin(vec2(dot(c, vec2(127.1, 311.7)), dot(c, vec2(269.5, 183.3)))) * 43758.5453);
}
"""
VORONOI = HASH + """
vec3 shade(vec2 p) {
    vec2 i = floor(p * 3.0);
    vec2 f = fract(p * 3.0);
    float m = 8.0;
    for (int y = -1; y <= 1; y++) {
        for (int x = -1; x <= 1; x++) {
            vec2 g = vec2(float(x), float(y));
            m = min(m, length(g + h2(i + g) - f));
        }
    }
    return vec3(m);
}
"""
TWO_NEAREST = HASH + """
vec3 shade(vec2 p) {
    vec2 n = floor(p);
    vec2 f = fract(p);
    float d1 = 8.0;
    float d2 = 8.0;
    for (int j = -1; j <= 1; j++) {
        for (int i = -1; i <= 1; i++) {
            vec2 g = vec2(float(i), float(j));
            float d = length(g + h2(n + g) - f);
            if (d < d1) { d2 = d1; d1 = d; } else if (d < d2) { d2 = d; }
        }
    }
    return vec3(1.0 - smoothstep(0.0, 0.1, d2 - d1), d1, 0.0);
}
"""
CELL_COLOUR = HASH + """
vec3 shade(vec2 p) {
    vec2 r = h2(floor(p * 4.0));
    return vec3(r, 0.5) * 0.8 + 0.1 * sin(p.x);
}
"""
CELL_CIRCLES = HASH + """
float shade(vec2 p) {
    vec2 c = 0.3 + 0.4 * h2(floor(p));
    return step(length(fract(p) - c), 0.2);
}
"""
IN_NOISE = HASH + """
float cellular(vec2 q) {
    vec2 i = floor(q);
    vec2 f = fract(q);
    float m = 8.0;
    for (int y = -1; y <= 1; y++) {
        for (int x = -1; x <= 1; x++) {
            vec2 g = vec2(float(x), float(y));
            m = min(m, length(g + h2(i + g) - f));
        }
    }
    return m;
}

vec3 shade(vec2 p) {
    return vec3(smoothstep(0.2, 0.25, cellular(p * 3.0)));
}
"""
SDF_UNION = """
float shade(vec2 p) {
    float a = length(p - vec2(0.3)) - 0.2;
    float b = length(p + vec2(0.3)) - 0.25;
    return step(0.0, min(a, b));
}
"""
SORTED = """
float shade(vec2 p) {
    vec2 c = floor(p * 5.0);
    vec2 f = fract(p * 5.0);
    vec4 h = fract(sin(vec4(c.x, c.x + 1.0, c.x, c.x + 1.0) * 12.9898
                       + vec4(c.y, c.y, c.y + 1.0, c.y + 1.0) * 78.233) * 43758.5453);
    vec4 dx = f.x - vec4(0.5, 1.5, 0.5, 1.5) + 0.8 * h;
    vec4 dy = f.y - vec4(0.5, 0.5, 1.5, 1.5) + 0.8 * h.wzyx;
    vec4 d = dx * dx + dy * dy;
    d.xy = (d.x < d.y) ? d.xy : d.yx;
    d.xz = (d.x < d.z) ? d.xz : d.zx;
    d.xw = (d.x < d.w) ? d.xw : d.wx;
    return sqrt(d.x);
}
"""
ON = RewriteOptions(sampled=True)


def _program(source: str) -> Program:
    return parse_shader(source, "<test>")


def _sampled(program: Program, options: RewriteOptions = ON) -> list[Node]:
    return [s.node for s in analyses_of(program, options).sites if s.kind == "sampled"]


# -- the offsets ------------------------------------------------------------------------------

@pytest.mark.parametrize("k", range(2, 33))
def test_offsets_have_the_kernels_mean_and_variance(k: int) -> None:
    o = np.array(offsets(k))
    assert o.shape == (k, 2)
    np.testing.assert_allclose(o.mean(axis=0), 0.0, atol=1e-12)
    cov = o.T @ o / k
    np.testing.assert_allclose(np.diag(cov), 1.0, atol=1e-12)
    if k >= 3:  # a pair cannot be isotropic: k = 2 is one antithetic pair on the diagonal
        assert abs(cov[0, 1]) < 1e-12


def test_offsets_are_stratified_in_radius() -> None:
    radii = sorted({round(float(np.hypot(*o)), 9) for o in offsets(8)})
    assert len(radii) == 2 and radii[0] < 1.2 < radii[1]  # the inner and outer half of the mass
    xs = [round(x, 9) for x, _ in offsets(4)]
    assert len(set(xs)) == 4  # a rotated grid: no two samples on one column


@pytest.mark.parametrize("k", [0, 1, 9, 16])
def test_a_sample_count_outside_two_to_eight_is_refused(k: int) -> None:
    with pytest.raises(ValueError, match=f"{MIN_SAMPLES} to {MAX_SAMPLES}"):
        check_samples(k)
    with pytest.raises(ValueError):
        RewriteOptions(sampled=True, samples=k)


# -- convergence to the sampling reference ----------------------------------------------------

def _pixels(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(7)
    p = rng.uniform(-2.0, 2.0, (n, 2)).astype(np.float32)
    dpdx = np.tile(np.array([[0.06, 0.015]], np.float32), (n, 1))
    dpdy = np.tile(np.array([[-0.01, 0.05]], np.float32), (n, 1))
    return p, dpdx, dpdy


def _reference(node: Node, point: Node, p: np.ndarray, dpdx: np.ndarray, dpdy: np.ndarray,
               count: int = 4096) -> np.ndarray:
    """The sub-expression averaged over `count` Gaussian offsets per pixel (the reference)."""
    o = np.random.default_rng(11).standard_normal((count, 2)).astype(np.float32) * SIGMA
    moved = (p[:, None, :] + o[None, :, 0:1] * dpdx[:, None, :]
             + o[None, :, 1:2] * dpdy[:, None, :])
    values = evaluate(node, {point: moved.reshape(-1, 2)})
    return values.reshape(len(p), count, -1).mean(axis=1)


@pytest.mark.parametrize("source", [VORONOI, TWO_NEAREST], ids=["f1", "two-nearest"])
def test_the_estimate_converges_to_the_sampling_reference(source: str) -> None:
    program = _program(source)
    bundle = analyses_of(program, ON)
    screen = bundle.screen
    p, dpdx, dpdy = _pixels(256)
    bindings = {screen.point: p, screen.dpdx: dpdx, screen.dpdy: dpdy}
    nodes = [s.node for s in bundle.sites if s.kind == "sampled"]
    assert nodes
    for node in nodes:
        reference = _reference(node, screen.point, p, dpdx, dpdy)
        plain = np.abs(evaluate(node, bindings) - reference).mean()
        error = {k: float(np.abs(evaluate(sampled_mean(node, screen, ir.fconst(SIGMA), k),
                                          bindings) - reference).mean())
                 for k in (2, 4, 8, 64)}  # 64: beyond the rule's 8, to show the limit
        assert error[2] < plain and error[8] < error[4] < error[2], (plain, error)
        assert error[8] < 0.5 * plain and error[64] < 0.2 * plain, (plain, error)


def test_the_spread_scales_with_the_coefficient() -> None:
    program = _program(VORONOI)
    bundle = analyses_of(program, ON)
    (node,) = _sampled(program)
    screen = bundle.screen
    p, dpdx, dpdy = _pixels(64)
    bindings = {screen.point: p, screen.dpdx: dpdx, screen.dpdy: dpdy}
    # a zero spread samples the centre k times: the original value
    at_zero = evaluate(sampled_mean(node, screen, ir.fconst(0.0), 4), bindings)
    np.testing.assert_allclose(at_zero, evaluate(node, bindings), atol=1e-6)


# -- the sites --------------------------------------------------------------------------------

def test_off_by_default_and_numbered_after_every_other_site() -> None:
    program = _program(TWO_NEAREST)
    assert _sampled(program, RewriteOptions()) == []
    before = analyses_of(program, RewriteOptions()).sites
    after = analyses_of(program, ON).sites
    assert [(s.index, s.node, s.rule) for s in after[:len(before)]] == [
        (s.index, s.node, s.rule) for s in before]
    extra = after[len(before):]
    assert [s.kind for s in extra] == ["sampled"] * 3
    d1, d2, colour = (s.node for s in extra)  # the two reductions, and the crack line on them
    assert d1.op == d2.op == "select" and colour.type == ir.VEC3


def test_a_chain_runs_through_swizzles() -> None:
    """Sorting a vector of squared distances in place (`d.xy = d.x < d.y ? d.xy : d.yx`, the
    cellular-noise idiom) rebuilds the vector around each φ-merge: still one chain."""
    nodes = _sampled(_program(SORTED))
    assert [n.op for n in nodes] == ["select", "call"]  # the last merge, and sqrt of its F1
    assert nodes[0].type == ir.VEC2 and nodes[1].attr == "sqrt"


def test_inside_a_noise_site_only_what_lies_beyond_the_noise_is_sampled() -> None:
    """A reduction inside a lattice-noise site would change nothing the noise's attenuation
    leaves (and verification keeps ties at k times the cost); what depends on the input only
    through it, beyond the noise, is sampled from the original: a real alternative."""
    sites = analyses_of(_program(IN_NOISE), ON).sites
    assert [s.kind for s in sites] == ["noise", "call", "sampled"]
    assert sites[2].node.type == ir.VEC3  # the whole smoothstep of the noise


def test_a_single_sdf_union_is_not_a_sampled_site() -> None:
    assert _sampled(_program(SDF_UNION)) == []


def test_a_per_cell_value_is_one_site_and_what_is_under_a_loop_is_not() -> None:
    """A per-cell colour is a `cell` site (its kernel-weighted average over the neighbouring
    cells, `rewrite/cells.py`), not also a sampled one; under a loop the minimum is sampled,
    not its nine hashes."""
    sites = analyses_of(_program(CELL_COLOUR), ON).sites
    assert [s.kind for s in sites if s.kind in ("cell", "sampled")] == ["cell"]
    assert next(s for s in sites if s.kind == "cell").node.type == ir.VEC3  # the whole colour
    assert len(_sampled(_program(VORONOI))) == 1


def test_a_per_cell_value_that_meets_the_point_in_its_cell_is_not_a_site() -> None:
    """`length(fract(p) − c)` with a per-cell centre c: the mean of c alone would blend two
    cells' circles; the product of a neighbour's value and its distance weight is the same."""
    assert _sampled(_program(CELL_CIRCLES)) == []


# -- emitted shaders, cost and a render -------------------------------------------------------

@pytest.mark.parametrize("source", [VORONOI, TWO_NEAREST], ids=["f1", "two-nearest"])
@pytest.mark.parametrize("k", [MIN_SAMPLES, MAX_SAMPLES])
def test_emitted_shaders_validate(source: str, k: int) -> None:
    program = _program(source)
    result = compile_program(program, CompileOptions(rewrite=RewriteOptions(sampled=True,
                                                                            samples=k)))
    assert any(s.rule == "sampled" and s.chosen for s in result.sites)
    assert "band-limited sampled" in result.glsl
    assert errors(standalone(result.glsl, program, shade_form=False)) == []


def _only_sampled(program: Program, k: int, search: bool = False) -> CompileOptions:
    sites = tuple(s.index for s in analyses_of(program, ON).sites if s.kind == "sampled")
    return CompileOptions(rewrite=RewriteOptions(sampled=True), sites=sites, as_shade=True,
                          samples={i: k for i in sites}, search_variant=search)


def test_per_site_sample_counts_shape_the_output() -> None:
    program = _program(VORONOI)
    two = compile_program(program, _only_sampled(program, 2)).glsl
    eight = compile_program(program, _only_sampled(program, 8)).glsl
    assert eight.count("sin(") > 3 * two.count("sin(")  # four times the loop's hashes


def test_the_output_costs_less_than_sixteen_samples() -> None:
    program = _program(VORONOI)
    original = emit_program(program, EmitOptions(as_kind="shade"))
    report = cost_report(original, compile_program(program, _only_sampled(program, 8)).glsl)
    assert report.ours is not None
    ratio = report.ratio()
    assert ratio is not None and ratio < 0.6  # 8 copies of the loop, the rest shared


@pytest.mark.slow
def test_a_render_is_closer_to_the_ground_truth_than_one_sample() -> None:
    program = _program(VORONOI)
    original = emit_program(program, EmitOptions(as_kind="shade"))
    ours = compile_program(program, _only_sampled(program, 8)).glsl
    size, cache = (64, 64), GroundTruthCache()
    base, limited = Renderer(original, size), Renderer(ours, size)
    views = SCENE.views("train")[:2]
    truth = [ground_truth(base, v, 256, GROUND_TRUTH_SEED, SIGMA, cache) for v in views]
    aliased = score([base.render(v, Sampling()) for v in views], truth).l2
    sampled = score([limited.render(v, Sampling()) for v in views], truth).l2
    assert sampled < 0.7 * aliased, (sampled, aliased)


def test_the_search_variant_keeps_the_sampled_site_switchable() -> None:
    program = _program(VORONOI)
    result = compile_program(program, _only_sampled(program, 4, search=True))
    assert "bl_site_on" in result.glsl
    assert errors(standalone(result.glsl, program, shade_form=True)) == []


def test_compile_cli_takes_a_sample_count(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "voronoi.glsl"
    shader.write_text(VORONOI, encoding="utf-8")
    out = tmp_path / "out.glsl"
    assert main(["compile", str(shader), "-o", str(out), "--sampled", "3", "--no-verify"]) == 0
    assert "sampled" in capsys.readouterr().out and "band-limited sampled" in out.read_text()
    with pytest.raises(SystemExit) as exc:
        main(["compile", str(shader), "-o", str(out), "--sampled", "9"])
    assert exc.value.code == 2


def test_verification_samples_the_residue_where_it_pays_and_only_there() -> None:
    """The default verified compile offers the sampled rule in a second pass (search/residue.py)
    and keeps it where it lowers the verified L2 on the main views by more than 10 % at no more
    than 16 spp's cost; a tie keeps the first pass."""
    program = _program(VORONOI)
    offer = sampled_options(program, CompileOptions())
    assert offer is not None and offer[0].rewrite.sampled
    offered, analyses = offer
    first = verified_compile(program, verify=VerifyOptions(sampled_pass=False))
    both = verified_compile(program)
    assert first.verdict is not None and both.verdict is not None
    assert not any(s.rule == "sampled" for s in first.sites)
    assert any(s.rule == "sampled" and s.kept for s in both.sites)
    before = first.verdict.original if first.verdict.fell_back else first.verdict.output
    main = len(both.options.views)  # the main views decide, and the mean over all falls too
    was, now = np.mean(before.per_view[:main]), np.mean(both.verdict.output.per_view[:main])
    assert now < GAIN * was and was - now > MIN_GAIN
    assert both.verdict.output.l2 < before.l2
    assert any("sampled the residue" in w for w in both.warnings)
    original = emit_program(program, EmitOptions(as_kind="shade"))
    ours = compile_program(program, replace(offered, sites=tuple(
        s.index for s in both.sites if s.kept), as_shade=True)).glsl
    ratio = cost_report(original, ours).ratio()
    assert ratio is not None and ratio <= 1.0
    # no gain over itself: the first pass stands
    assert better_pass(program, offered, analyses, both, both) is both


def test_no_second_pass_where_the_caller_chose_sites_or_the_rule_or_there_is_no_residue() -> None:
    program = _program(VORONOI)
    assert sampled_options(program, CompileOptions(rewrite=ON)) is None
    assert sampled_options(program, CompileOptions(sites=(0,))) is None
    assert sampled_options(_program(SDF_UNION), CompileOptions()) is None
