"""Motion blur (`--shutter T`): time as a third kernel dimension (analysis/time_kernel.py).

The footprint's time term against Monte Carlo over (space, time), the covariance's time term,
the time-sampled renderer against a sum of still frames, and the diagnostics."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from bandlimit.analysis.numeric import evaluate as evaluate_ir
from bandlimit.analysis.time_kernel import time_kernel
from bandlimit.back.glsl import EmitOptions, emit_program, emitted_errors
from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, RewriteOptions, analyses_of, compile_program
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import parse_shader
from bandlimit.glslang import errors
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import score
from bandlimit.render.sampling import Renderer, Sampling, sample_table, time_uniform
from bandlimit.render.scene import View
from bandlimit.rewrite.sites import site_argument

# a curved argument (not affine in p or t), so the test sees the linearisation's size too
CURVED = """
vec3 shade(vec2 p) {
    return vec3(fract(p.x * sin(iTime) + 0.3 * p.y * p.y + iTime * iTime));
}
"""
SCROLL = "vec3 shade(vec2 p) { return vec3(step(0.5, fract(p.x * 0.25 + iTime))); }\n"
RIPPLE = """uniform float u_time;
vec3 shade(vec2 p) {
    float d = length(p - vec2(4.0, 4.0));
    return vec3(0.5 + 0.5 * sin(d - u_time * 6.0));
}
"""


def _shutter(t: float) -> CompileOptions:
    return CompileOptions(rewrite=RewriteOptions(shutter=t))


def _leaf(root: Node, op: str, name: str) -> Node:
    return next(n for n in topological(root) if n.op == op and n.attr == name)


def _site_width(src: str, shutter: float) -> tuple[Node, Node, dict[str, Node]]:
    program = parse_shader(src, "curved.glsl")
    bundle = analyses_of(program, RewriteOptions(shutter=shutter))
    arg = site_argument(next(s for s in bundle.sites if s.rule == "fract"), bundle.table)
    leaves = {"p": bundle.screen.point, "dpdx": bundle.screen.dpdx, "dpdy": bundle.screen.dpdy}
    if any(n.op == Op.UNIFORM for n in topological(arg)):
        leaves["t"] = _leaf(arg, Op.UNIFORM, "iTime")
    return arg, bundle.footprint.width(arg), leaves


def test_time_term_of_the_width_matches_monte_carlo_over_space_and_time() -> None:
    """w² = σ²|∇a|² + (∂a/∂t)²·T²/12 against the sample variance of a(p + Jδ, t0 + τ),
    δ ~ N(0, I), τ ~ U(−T/2, T/2), for a small pixel (where the linearisation holds)."""
    shutter, t0 = 0.02, 0.7
    p0 = np.array([[1.3, -0.8]], np.float32)
    dpdx = np.array([[0.004, 0.001]], np.float32)
    dpdy = np.array([[-0.0015, 0.003]], np.float32)
    arg, width, leaves = _site_width(CURVED, shutter)
    bind = {leaves["p"]: p0, leaves["dpdx"]: dpdx, leaves["dpdy"]: dpdy,
            leaves["t"]: np.array([[t0]], np.float32)}
    w = float(evaluate_ir(width, bind)[0, 0])
    rng = np.random.default_rng(5)
    n = 200_000
    delta = rng.standard_normal((n, 2))
    tau = (rng.random((n, 1)) - 0.5) * shutter
    p = (p0 + delta[:, :1] * dpdx + delta[:, 1:] * dpdy).astype(np.float64)
    a = evaluate_ir(arg, {leaves["p"]: p.astype(np.float32),
                          leaves["t"]: (t0 + tau).astype(np.float32)})[:, 0].astype(np.float64)
    # a's own value: float32 rounding of |a| ~ 1 is 6e-8, far under the spread of 0.01
    measured = float(a.std())
    assert measured == pytest.approx(w, rel=0.02)
    # and the time term is what makes the difference (the spatial width alone is far off)
    _, still, _ = _site_width(CURVED, 0.0)
    w_still = float(evaluate_ir(still, bind)[0, 0])
    assert abs(measured - w_still) > 0.3 * measured
    slope_t = p0[0, 0] * math.cos(t0) + 2 * t0  # ∂a/∂t at (p0, t0)
    assert w * w == pytest.approx(w_still**2 + slope_t**2 * shutter**2 / 12, rel=1e-3)


def test_covariance_of_a_product_gains_the_time_term() -> None:
    """E[a·b] for a, b moving with time: the product site's first-order covariance includes
    ∂a/∂t·∂b/∂t·T²/12; checked against Monte Carlo of the product over time alone (the pixel
    at one point: dpdx = dpdy = 0)."""
    src = ("vec3 shade(vec2 p) { float a = p.x + 2.0 * iTime; float b = p.y - 3.0 * iTime;"
           " return vec3(a * b); }\n")
    program = parse_shader(src, "prod.glsl")
    still = compile_program(program)
    blurred = compile_program(program, _shutter(0.4))
    assert "product" in [s.kind for s in blurred.sites]
    # −6·T²/12 = −0.08: the covariance of 2τ and −3τ, τ ~ U(−0.2, 0.2)
    assert "0.08" in blurred.glsl and "0.08" not in still.glsl
    rng = np.random.default_rng(1)
    tau = (rng.random(400_000) - 0.5) * 0.4
    x, y, t0 = 0.5, 0.25, 1.0
    mc = np.mean((x + 2 * (t0 + tau)) * (y - 3 * (t0 + tau)))
    closed = (x + 2 * t0) * (y - 3 * t0) - 6 * 0.4**2 / 12
    assert mc == pytest.approx(closed, abs=2e-3)


def test_output_is_unchanged_without_a_shutter_and_validates_with_one() -> None:
    program = parse_shader(SCROLL, "scroll.glsl")
    plain = compile_program(program)
    assert compile_program(program, _shutter(0.0)).glsl == plain.glsl
    blurred = compile_program(program, _shutter(0.25))
    assert blurred.glsl != plain.glsl and "shutter=0.25" in blurred.glsl.splitlines()[1]
    assert "time 'iTime' averaged over a shutter of 0.25" in blurred.report
    assert not blurred.exact  # the box in time is taken as a Gaussian: approximate
    for result in (blurred, compile_program(parse_shader(RIPPLE, "r.glsl"), _shutter(0.1))):
        implicit = "" if "uniform float u_time" in result.glsl else "uniform float iTime;\n"
        assert errors("#version 330\n" + implicit + result.glsl + "out vec4 o;\nvoid main() "
                      "{ o = vec4(shade_bl(gl_FragCoord.xy), 1.0); }\n") == []
    main_form = parse_shader("uniform float u_time;\nuniform vec2 u_resolution;\nvoid main() {\n"
                             "  vec2 st = gl_FragCoord.xy / u_resolution;\n  gl_FragColor = "
                             "vec4(vec3(step(0.5, fract(st.x * 8.0 + u_time))), 1.0);\n}\n",
                             "bos.glsl")
    out = compile_program(main_form, _shutter(0.5))
    assert "u_time" in out.glsl and emitted_errors(out.glsl, main_form) == []


def test_a_shutter_without_a_clock_is_an_error(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    still = parse_shader("vec3 shade(vec2 p) { return vec3(fract(p.x)); }\n", "s.glsl")
    with pytest.raises(BandlimitError) as err:
        time_kernel(still.result, 0.5)
    assert "reads no time uniform" in err.value.diagnostics[0].message
    assert "iTime, iGlobalTime, u_time, uTime, time" in (err.value.diagnostics[0].hint or "")
    assert time_kernel(still.result, 0.0) is None
    two = parse_shader("uniform float time;\nvec3 shade(vec2 p) { return vec3(fract(p.x + "
                       "time + iTime)); }\n", "two.glsl")
    with pytest.raises(BandlimitError, match="several time uniforms"):
        compile_program(two, _shutter(0.1))
    shader = tmp_path / "s.glsl"
    shader.write_text("vec3 shade(vec2 p) { return vec3(fract(p.x)); }\n")
    out = tmp_path / "o.glsl"
    assert main(["compile", str(shader), "-o", str(out), "--shutter", "0.5"]) == 2
    assert "--shutter: error: the shader reads no time uniform" in capsys.readouterr().err
    assert not out.exists()
    moving = tmp_path / "m.glsl"
    moving.write_text(SCROLL)
    assert main(["compile", str(moving), "-o", str(out), "--shutter", "0.5",
                 "--footprint", "paper"]) == 2
    assert "--footprint jacobian" in capsys.readouterr().err
    with pytest.raises(SystemExit) as bad:
        main(["compile", str(moving), "-o", str(out), "--shutter", "-1"])
    assert bad.value.code == 2 and "a shutter interval" in capsys.readouterr().err
    assert main(["render", str(moving), "-o", str(tmp_path / "a.png"), "--shutter", "0.5",
                 "--res", "8"]) == 2
    assert "it needs --spp of 2 or more" in capsys.readouterr().err


def test_time_offsets_are_stratified_and_leave_the_spatial_offsets_alone() -> None:
    still = sample_table(Sampling("gaussian", 16, seed=3))
    timed = sample_table(Sampling("gaussian", 16, seed=3, shutter=0.5))
    assert np.array_equal(still[..., :3], timed[..., :3]) and not still[..., 3].any()
    t = timed[..., 3]
    assert t.min() >= -0.25 and t.max() <= 0.25
    strata = np.sort(np.floor((t + 0.25) / 0.5 * 16).astype(int), axis=1)
    assert (strata == np.arange(16)).all()  # one sample per sixteenth of the shutter
    assert not np.array_equal(np.argsort(t[0]), np.argsort(t[1]))  # order differs per set
    assert Sampling("gaussian", 16, 3).key() == "gaussian:16:3:1.0"  # old cache keys
    assert Sampling("gaussian", 16, 3, shutter=0.5).key() != Sampling("gaussian", 16, 3).key()
    with pytest.raises(ValueError, match="no time samples"):
        Sampling("center", 1, shutter=0.5)
    assert time_uniform(SCROLL) == "iTime" and time_uniform(RIPPLE) == "u_time"
    assert time_uniform("vec3 shade(vec2 p) { float time = 1.0; return vec3(time); }") is None


@pytest.mark.slow
def test_time_sampled_render_is_the_average_of_still_frames_and_the_shutter_output_wins(
        tmp_path: Path) -> None:
    """The renderer's space × time samples against a sum of still frames at the stratum
    centres (one uniform clock per frame, as a user would script it); then `compile
    --shutter` against that truth: better than the still compile and than 16 spp."""
    view, size, shutter, t0 = View(yaw_deg=30.0, height=1.5, pitch_deg=50.0), 32, 0.5, 1.3
    program = parse_shader(RIPPLE, "ripple.glsl")
    shade = emit_program(program, EmitOptions(as_kind="shade"))
    renderer = Renderer(shade, size, uniforms={"u_time": t0})
    timed = renderer.render(view, Sampling("gaussian", 512, seed=2, shutter=shutter))
    frames = []
    for k in range(32):
        renderer.uniforms = {"u_time": t0 + ((k + 0.5) / 32 - 0.5) * shutter}
        frames.append(renderer.render(view, Sampling("gaussian", 64, seed=10 + k)))
    stacked = np.mean(frames, axis=0)
    assert float(np.abs(timed - stacked).mean()) < 0.01
    renderer.uniforms = {"u_time": t0}
    frozen = renderer.render(view, Sampling("gaussian", 512, seed=2))
    assert float(np.abs(frozen - stacked).mean()) > 0.05  # the motion is really there

    cache = GroundTruthCache(tmp_path)
    truth = ground_truth(renderer, view, 512, 7, cache=cache, shutter=shutter)
    again = ground_truth(renderer, view, 512, 7, cache=cache, shutter=shutter)
    assert cache.hits == 1 and np.array_equal(truth, again)
    assert not np.array_equal(truth, ground_truth(renderer, view, 512, 7, cache=cache))

    # moving edges (a scrolling pulse train), a view magnified at the bottom and minified
    # at the top: measured 0.027 for the shutter output, 0.105 still, 0.110 at 16 spp
    view, shutter = View(yaw_deg=30.0, height=4.0, pitch_deg=30.0), 0.3
    scroll = parse_shader(SCROLL, "scroll.glsl")
    shade = emit_program(scroll, EmitOptions(as_kind="shade"))
    truth = ground_truth(Renderer(shade, size, uniforms={"iTime": t0}), view, 512, 7,
                         cache=cache, shutter=shutter)

    def l2(source: str, sampling: Sampling = Sampling()) -> float:
        image = Renderer(source, size, uniforms={"iTime": t0}).render(view, sampling)
        return score([image], [truth]).l2

    blurred = l2(compile_program(scroll, _shutter(shutter)).glsl)
    still = l2(compile_program(scroll).glsl)
    supersampled = l2(shade, Sampling("gaussian", 16, seed=3, shutter=shutter))
    assert blurred < 0.5 * still and blurred < 0.5 * supersampled


@pytest.mark.slow
def test_eval_with_a_shutter_records_it(tmp_path: Path) -> None:
    from bandlimit.render.evaluate import evaluate
    from bandlimit.report.results import measurement_record

    program = parse_shader(SCROLL, "scroll.glsl")
    shade = emit_program(program, EmitOptions(as_kind="shade"))
    result = evaluate(shade, compile_program(program, _shutter(0.3)).glsl, resolution=24,
                      gt_spp=64, uniforms={"iTime": 1.3}, shutter=0.3, frames=1,
                      timing_resolution=24, progress=False, cache=GroundTruthCache(tmp_path))
    record = measurement_record(result, "scroll")
    assert record["shutter"] == 0.3
    assert record["methods"]["bandlimited"]["l2"] < record["methods"]["16spp"]["l2"]
    assert "shutter" not in measurement_record(
        evaluate(shade, None, resolution=8, gt_spp=4, frames=1, timing_resolution=8,
                 progress=False, cache=GroundTruthCache(tmp_path)), "scroll")


@pytest.mark.slow
def test_shutter_steps_bring_a_fast_edge_nearer_the_box(tmp_path: Path) -> None:
    """Close up, where motion dominates the footprint, one Gaussian of the box's variance
    blurs a moving edge into an erf where the box makes a linear ramp; K Gaussians, one per
    K-th of the shutter, keep the variance and near the ramp (measured here: L2 0.044 for
    K = 1, 0.012 for K = 3, 0.036 for 16 space × time samples)."""
    view, size, shutter, t0 = View(yaw_deg=30.0, height=1.5, pitch_deg=50.0), 32, 0.3, 1.3
    program = parse_shader(SCROLL, "scroll.glsl")
    shade = emit_program(program, EmitOptions(as_kind="shade"))
    truth = ground_truth(Renderer(shade, size, uniforms={"iTime": t0}), view, 512, 7,
                         cache=GroundTruthCache(tmp_path), shutter=shutter)

    def l2(steps: int) -> float:
        options = CompileOptions(rewrite=RewriteOptions(shutter=shutter, shutter_steps=steps))
        glsl = compile_program(program, options).glsl
        body = glsl[glsl.index("shade_bl(vec2 p, vec2 dpdx"):]
        assert body.count("bl_pulsetrain(") == steps  # one helper per part of the shutter
        image = Renderer(glsl, size, uniforms={"iTime": t0}).render(view, Sampling())
        return score([image], [truth]).l2

    one, three = l2(1), l2(3)
    assert three < 0.6 * one
    with pytest.raises(ValueError, match="shutter steps"):
        RewriteOptions(shutter=0.1, shutter_steps=0)


ROTATE = """vec3 shade(vec2 p) {
    float a = iTime * 0.5;
    vec2 q = mat2(cos(a), sin(a), -sin(a), cos(a)) * p * 0.5;
    return vec3(mod(floor(q.x) + floor(q.y), 2.0));
}
"""


@pytest.mark.slow
def test_a_rotating_checker_keeps_its_two_waves_at_the_same_instant(tmp_path: Path) -> None:
    """A rotation moves both coordinates of the checker together: the pattern's product is
    averaged per part of the shutter (`BandLimiter.joint`), not taken as the product of two
    time averages (measured here: 0.031 with K = 3, 0.052 with K = 1, 0.154 at 16 spp; the
    product of the K = 3 time averages, before `joint`, was worse than K = 1)."""
    view, size, shutter, t0 = View(yaw_deg=10.0, height=16.0), 96, 0.25, 1.3
    program = parse_shader(ROTATE, "rotate.glsl")
    three = compile_program(program, CompileOptions(
        rewrite=RewriteOptions(shutter=shutter, shutter_steps=3)))
    body = three.glsl[three.glsl.index("shade_bl(vec2 p, vec2 dpdx"):]
    assert body.count("bl_pulsetrain") == 6  # three parts of each wave
    shade = emit_program(program, EmitOptions(as_kind="shade"))
    truth = ground_truth(Renderer(shade, size, uniforms={"iTime": t0}), view, 512, 7,
                         cache=GroundTruthCache(tmp_path), shutter=shutter)

    def l2(glsl: str) -> float:
        image = Renderer(glsl, size, uniforms={"iTime": t0}).render(view, Sampling())
        return score([image], [truth]).l2

    one = compile_program(program, CompileOptions(
        rewrite=RewriteOptions(shutter=shutter, shutter_steps=1))).glsl
    assert l2(three.glsl) < 0.75 * l2(one)
