"""texture() on a mipmapped sampler through textureGrad with the propagated footprint."""

from __future__ import annotations

import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import l2_error
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import SCENE
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.texture import TEXTURE_SCALE
from bandlimit.textures import generated_texture, random_texture, textures_for

SHADER = """
uniform sampler2D tex;
vec3 shade(vec2 p) {
    return texture(tex, p * 0.5).rgb;
}
"""


def test_texture_becomes_texture_grad() -> None:
    program = parse_shader(SHADER)
    result = compile_program(program)
    assert [(s.kind, s.rule) for s in result.sites] == [("texture", "texture")]
    body = result.glsl.split("shade_bl(vec2 p, vec2 dpdx")[1]
    assert "textureGrad(tex, p * 0.5" in body and "texture(" not in body
    assert f"{TEXTURE_SCALE:.4f}"[:5] in body  # k·σ·∂uv/∂x with k = √5
    paper = compile_program(program, CompileOptions(rewrite=RewriteOptions(footprint="paper")))
    assert "textureGrad" in paper.glsl  # axis-aligned widths as the two gradients
    off = compile_program(program, CompileOptions(rewrite=RewriteOptions(textures=False)))
    assert off.sites == () and "textureGrad" not in off.glsl


def test_texture_grad_beats_one_sample(tmp_path) -> None:  # type: ignore[no-untyped-def]
    program = parse_shader(SHADER)
    textures = {"tex": random_texture(64, 7)}
    original = emit_program(program, EmitOptions(as_kind="shade"))
    compiled = compile_program(program, CompileOptions(as_shade=True)).glsl
    cache = GroundTruthCache(tmp_path)
    base = Renderer(original, 64, textures=textures)
    candidate = Renderer(compiled, 64, textures=textures)
    errors = []
    for view in SCENE.views("train")[:2]:
        truth = ground_truth(base, view, 256, 1, 1.0, cache)
        errors.append((l2_error(base.render(view), truth), l2_error(candidate.render(view), truth)))
    one, ours = np.mean(errors, axis=0)
    assert ours < 0.8 * one, (one, ours)


def test_generated_textures_are_deterministic() -> None:
    a, b = generated_texture("random64"), generated_texture("random64")
    assert a.shape == (64, 64, 4) and a.dtype == np.uint8 and np.array_equal(a, b)
    assert np.all(a[..., 3] == 255) and 100 < a[..., :3].mean() < 155
    assert not np.array_equal(random_texture(64, 1), random_texture(64, 2))
    assert set(textures_for("brick")) == {"bricks_random"} and textures_for("step") == {}
