"""Gabor noise that fades (`rewrite/noise.py`, `analysis/footprint.gabor_live`): a kernel whose
filtered amplitude bound is below `FADE_THRESHOLD` is a real branch that yields 0, one `if` per
layer (its hashes, kernels and footprint slopes), and the branch form renders what the select
form does."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.analysis.footprint import FADE_THRESHOLD, gabor_live
from bandlimit.analysis.gabor import kernel_sum
from bandlimit.analysis.numeric import evaluate
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader, parse_shader
from bandlimit.rewrite.kernel_forms import gabor
from bandlimit.shaders import builtin_path

RNG = np.random.default_rng(20261225)
TOOLS = all(shutil.which(t) for t in ("glslangValidator", "spirv-opt", "spirv-dis"))


def _cases(n: int, scale: float) -> tuple[np.ndarray, ...]:
    mu = RNG.uniform(-1.5, 1.5, (n, 2))
    alpha = RNG.uniform(2.0, 40.0, n)
    k = RNG.uniform(-12.0, 12.0, (n, 2))
    phase = RNG.uniform(-3.0, 3.0, n)
    # footprints from a hundredth of a cell to hundreds, some nearly rank 1
    jx = RNG.normal(size=(n, 2)) * np.exp(RNG.uniform(-4.6, np.log(scale), (n, 1)))
    jy = RNG.normal(size=(n, 2)) * np.exp(RNG.uniform(-4.6, np.log(scale), (n, 1)))
    return mu, alpha, k, phase, jx, jy


def _live(alpha: np.ndarray, jx: np.ndarray, jy: np.ndarray) -> np.ndarray:
    """`gabor_live` evaluated by the IR's numpy evaluator (float64)."""
    a, x, y = ir.input_("a", ir.FLOAT), ir.input_("jx", ir.VEC2), ir.input_("jy", ir.VEC2)
    return evaluate(gabor_live(a, x, y), {a: alpha[:, None], x: jx, y: jy})[:, 0]


def test_a_kernel_the_condition_drops_is_below_the_threshold() -> None:
    mu, alpha, k, phase, jx, jy = _cases(20000, 300.0)
    value = gabor(mu, alpha, k, phase, jx, jy)
    live = _live(alpha, jx, jy).astype(bool)
    assert 0.1 < live.mean() < 0.9  # both sides are exercised
    assert np.all(np.abs(value[~live]) <= FADE_THRESHOLD)
    # the bound itself: |bl_gabor| ≤ det(I + 2αS)^(−½) everywhere
    s11, s22 = jx[:, 0] ** 2 + jy[:, 0] ** 2, jx[:, 1] ** 2 + jy[:, 1] ** 2
    cross = jx[:, 0] * jy[:, 1] - jx[:, 1] * jy[:, 0]
    det = 1 + 2 * alpha * (s11 + s22) + 4 * alpha**2 * cross**2
    assert np.all(np.abs(value) <= det**-0.5 * (1 + 1e-12))
    assert np.array_equal(live, det < FADE_THRESHOLD**-2)


def test_the_condition_in_float32_at_the_extremes() -> None:
    # a footprint of 1e5 cells (det ~ 1e21 in float32 is finite) and of none at all
    alpha = np.array([16.0, 16.0, 16.0])
    jx = np.array([[1e5, 0.0], [0.0, 0.0], [3.0, 3.0]], dtype=np.float32)
    jy = np.array([[0.0, 1e5], [0.0, 0.0], [3.0, 3.0]], dtype=np.float32)  # the last: rank 1
    assert list(_live(alpha, jx, jy).astype(bool)) == [False, True, True]


LAYERED = """
float h(vec2 c) { return fract(sin(dot(c, vec2(12.9898, 78.233))) * 43758.5453); }
float layer(vec2 q) {
    vec2 c = floor(q);
    vec2 d = q - c - vec2(h(c), 0.5);
    return 0.7 * ((2.0 * h(c) - 1.0) * exp(-16.0 * dot(d, d)) * cos(dot(vec2(6.0, 2.0), d)))%s;
}
vec3 shade(vec2 p) { return vec3(layer(p * 2.0)); }
"""


@pytest.mark.parametrize(("extra", "fades"), [("", True), (" - 0.2", True),
                                              (" + 0.1 * q.x", False)])
def test_a_layer_fades_only_when_it_is_a_sum_of_kernels(extra: str, fades: bool) -> None:
    program = parse_shader(LAYERED % extra)
    layer = next(n for n, c in program.calls.items() if c.name == "layer")
    from bandlimit.analysis.dependence import input_dependence
    deps = input_dependence(program.result, program.input)
    found = kernel_sum(layer, program.input, lambda n: bool(deps.get(n, True)))
    assert (len(found) == 1) == fades


def _compiled(name: str) -> str:
    return compile_program(load_shader(builtin_path(name)), CompileOptions(as_shade=True)).glsl


def test_each_layer_of_noise1_is_one_if() -> None:
    text = _compiled("noise1").split("shade_bl(vec2 p, vec2 dpdx")[1]
    assert text.count("if (_t") == 2 and text.count("} else {") == 2
    head = text.split("if (_t")[0]
    assert "bl_gabor(" not in head and "sin(" not in head  # kernels and hashes inside
    assert text.count("bl_gabor(") == 16


@pytest.mark.parametrize("name", ["noise1", "noise2"])
def test_the_branch_form_renders_what_the_select_form_does(
        name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    from bandlimit.back.glsl import branches
    from bandlimit.render.evaluate import render_view
    from bandlimit.render.scene import SCENE

    branched = _compiled(name)
    with monkeypatch.context() as m:
        m.setattr(branches, "is_branch", lambda node: False)
        selected = _compiled(name)
    assert "if (_t" in branched and "if (_t" not in selected.split("shade_bl(vec2 p, vec2 dpdx")[1]
    views = SCENE.views("train")  # at 48², a fifth to two fifths of their pixels skip a layer
    for view in (views[0], views[-1]):
        a = render_view(branched, view, resolution=48, progress=False)
        b = render_view(selected, view, resolution=48, progress=False)
        np.testing.assert_allclose(a, b, atol=1e-5)  # float32 rounding of reordered code


@pytest.mark.skipif(not TOOLS, reason="the cost model needs glslang-tools and spirv-tools")
def test_faded_layers_cost_less_at_the_far_views() -> None:
    from bandlimit.render.cost import dynamic_cost, shader_cost

    glsl = _compiled("noise1")
    far = dynamic_cost(glsl)
    assert far.paths > 1
    # measured 482 of 561: at 1/1024 a layer has faded in a tenth to a fifth of the far half
    assert far.ops < 0.95 * shader_cost(glsl).ops


def test_a_width_drops_the_common_sign_of_an_abs() -> None:
    # noise2's coast line: the slopes of |t| are sign(t)·∇t, and t is the unfiltered noise
    from bandlimit.analysis.footprint import JacobianFootprint, ScreenInputs

    p = ir.input_("p", ir.VEC2)
    screen = ScreenInputs.for_input(p)
    fp = JacobianFootprint(screen)
    t = ir.call("sin", [ir.mul(ir.component(p, 0), ir.component(p, 1))])
    w_abs, w = fp.width(ir.call("abs", [t])), fp.width(t)
    assert w_abs is w  # the same node: no sign, no second copy of t
    dx, _ = fp.gradient(ir.call("abs", [t]))
    assert dx is not None and dx.op == "mul" and dx.args[0].attr == "sign"  # slopes keep it
