"""Sampling and the wrapper: determinism, sample sets, the estimator, uniforms, textures."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import ndtr

from bandlimit.render.quad import ShaderCompileError
from bandlimit.render.sampling import Renderer, Sampling, hash_salt, sample_table
from bandlimit.render.scene import SCENE, pixel_centres
from bandlimit.shaders import builtin_path

CHECKER = builtin_path("checker2").read_text()  # type: ignore[union-attr]
VIEW = SCENE.train[0]
N = 64


def test_same_seed_is_bit_identical_and_another_seed_is_not() -> None:
    a = Renderer(CHECKER, N).render(VIEW, Sampling("gaussian", 64, seed=3))
    b = Renderer(CHECKER, N).render(VIEW, Sampling("gaussian", 64, seed=3))
    c = Renderer(CHECKER, N).render(VIEW, Sampling("gaussian", 64, seed=4))
    assert a.tobytes() == b.tobytes()
    assert not np.array_equal(a, c)
    s1 = Renderer(CHECKER, N).render(VIEW, Sampling("stratified", 16, seed=3))
    s2 = Renderer(CHECKER, N).render(VIEW, Sampling("stratified", 16, seed=3))
    assert s1.tobytes() == s2.tobytes()


def test_gaussian_table_is_seeded_standard_normal_with_sigma() -> None:
    t = sample_table(Sampling("gaussian", 2048, seed=1, sigma=1.5))
    assert t.shape == (2, 2048, 4) and t.dtype == np.float32
    xy = t[..., :2].reshape(-1, 2)
    assert np.all(np.abs(xy.mean(axis=0)) < 0.06)
    assert np.all(np.abs(xy.std(axis=0) - 1.5) < 0.05)
    assert np.all(t[..., 2] == 1.0)
    assert np.array_equal(t, sample_table(Sampling("gaussian", 2048, seed=1, sigma=1.5)))
    assert not np.array_equal(t, sample_table(Sampling("gaussian", 2048, seed=2, sigma=1.5)))


def test_stratified_table_has_one_sample_per_cell_of_equal_gaussian_mass() -> None:
    t = sample_table(Sampling("stratified", 16, seed=0))
    u = ndtr(t[..., :2].astype(np.float64))  # back to the unit square
    cells = np.floor(u * 4).astype(int)
    for row in cells:
        assert len({(int(i), int(j)) for i, j in row}) == 16
    assert np.all(t[..., 2] == 1.0)


def test_bad_samplings_are_refused() -> None:
    with pytest.raises(ValueError, match="square"):
        Sampling("stratified", 15)
    with pytest.raises(ValueError):
        Sampling("center", 4)
    with pytest.raises(ValueError):
        Sampling("gaussian", 0)


def _lowbias32(x: np.ndarray) -> np.ndarray:
    x = x.astype(np.uint32)
    x ^= x >> np.uint32(16)
    x *= np.uint32(0x7FEB352D)
    x ^= x >> np.uint32(15)
    x *= np.uint32(0x846CA68B)
    x ^= x >> np.uint32(16)
    return x


def test_gpu_estimate_equals_a_float64_reference_of_rotated_sets() -> None:
    # Reproduces the per-quad hash, rotation and set choice in numpy: the GPU's pixel values
    # must be exactly this weighted mean (up to float32 rounding).
    source = "vec3 shade(vec2 p) { return vec3(sin(p.x), cos(p.y), 0.25 * sin(p.x + p.y)); }"
    sampling = Sampling("gaussian", 16, seed=7)
    image = Renderer(source, N).render(VIEW, sampling, on_chunk=None)
    table = sample_table(sampling).astype(np.float64)
    sx, sy = pixel_centres(N, N)
    qx, qy = (sx.astype(np.uint32) >> 1), (sy.astype(np.uint32) >> 1)
    h = _lowbias32(qx ^ _lowbias32(qy ^ np.uint32(hash_salt(sampling))))
    angle = (h >> np.uint32(8)).astype(np.float64) * (2 * math.pi / 2**24)
    sets = (_lowbias32(h ^ np.uint32(0x9E3779B9)) % np.uint32(sampling.sets)).astype(int)
    o = table[sets]  # (N, N, count, 4)
    c, s = np.cos(angle)[..., None], np.sin(angle)[..., None]
    ox, oy = c * o[..., 0] - s * o[..., 1], s * o[..., 0] + c * o[..., 1]
    assert len(np.unique(sets)) > 8 and len(np.unique(angle)) > N * N / 8  # decorrelated
    near = slice(0, N // 2)  # the bottom half, where float32 p is accurate to 1e-6
    p = VIEW.plane_points(sx[near, :, None] + ox[near], sy[near, :, None] + oy[near], N, N)
    values = np.stack([np.sin(p[..., 0]), np.cos(p[..., 1]), 0.25 * np.sin(p[..., 0] + p[..., 1])], -1)
    w = o[near][..., 2:3]
    expected = np.sum(w * values, axis=2) / np.sum(w, axis=2)
    np.testing.assert_allclose(image[near], expected, atol=2e-4)


def test_chunked_draws_accumulate_to_one_draw() -> None:
    r = Renderer(CHECKER, N)
    sampling = Sampling("gaussian", 96, seed=1)
    one = r.frame(VIEW, sampling, samples_per_draw=96)
    one.run()
    whole = one.read()
    many = r.frame(VIEW, sampling, samples_per_draw=7)
    assert len(many.chunks) == 14
    many.run()
    np.testing.assert_allclose(many.read(), whole, atol=1e-5)


def test_center_sample_is_the_plane_point_and_return_types_become_rgb() -> None:
    sx, sy = pixel_centres(N, N)
    p = VIEW.plane_points(sx, sy, N, N)
    vec4 = Renderer("vec4 shade(vec2 p) { return vec4(p * 0.01, 0.5, 9.0); }", N).render(VIEW)
    np.testing.assert_allclose(vec4[..., :2], p * 0.01, rtol=1e-4, atol=1e-6)
    assert np.all(vec4[..., 2] == 0.5)
    scalar = Renderer("float shade(vec2 p) { return 0.25; }", N).render(VIEW)
    assert np.all(scalar == 0.25)


def test_shade_bl_receives_the_analytic_footprint() -> None:
    source = "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) { return vec3(dpdx, dpdy.y); }"
    image = Renderer(source, N).render(VIEW)
    sx, sy = pixel_centres(N, N)
    jac = VIEW.jacobian(sx, sy, N, N)
    np.testing.assert_allclose(image[..., :2], jac[..., :, 0], rtol=1e-4, atol=1e-7)
    np.testing.assert_allclose(image[..., 2], jac[..., 1, 1], rtol=1e-4)


def test_shadertoy_defaults_user_uniforms_and_undeclared_inputs() -> None:
    source = """#version 330
uniform float gain;
vec3 shade(vec2 p) { return vec3(iResolution.x / 1000.0, iTime + iMouse.x, gain); }
"""
    image = Renderer(source, (48, 32), uniforms={"gain": 0.75}).render(VIEW)
    assert image.shape == (32, 48, 3)
    # a shader reading iResolution is screen-space: it sees the fixed 512² screen, not 48×32
    assert np.allclose(image[..., 0], 0.512) and np.all(image[..., 1] == 0.0)
    assert np.all(image[..., 2] == 0.75)
    later = Renderer(source, (48, 32), uniforms={"gain": 0.0, "iTime": 0.5}).render(VIEW)
    assert np.all(later[..., 1] == 0.5) and np.all(later[..., 2] == 0.0)


def test_textures_are_uploaded_mipmapped_with_the_image_bottom_at_v0() -> None:
    image = np.zeros((8, 8, 4), dtype=np.uint8)
    image[:4] = (255, 0, 0, 255)  # top half red
    image[4:] = (0, 0, 255, 255)  # bottom half blue
    source = """uniform sampler2D tex;
vec3 shade(vec2 p) { return textureLod(tex, vec2(0.5, 0.25), 0.0).rgb
                          + textureLod(tex, vec2(0.5, 0.75), 0.0).rgb * vec3(0.5); }"""
    out = Renderer(source, 16, textures={"tex": image}).render(VIEW)
    np.testing.assert_allclose(out[0, 0], (0.5, 0.0, 1.0), atol=1e-6)  # v=0.25 blue, v=0.75 red
    top_mip = """uniform sampler2D tex;
vec3 shade(vec2 p) { return textureLod(tex, vec2(0.5), 3.0).rgb; }"""
    mean = Renderer(top_mip, 16, textures={"tex": image}).render(VIEW)
    np.testing.assert_allclose(mean[0, 0], (0.5, 0.0, 0.5), atol=2e-2)  # the 1×1 level


def test_compile_errors_point_at_the_user_line() -> None:
    with pytest.raises(ShaderCompileError, match=r"0:2\(|0:2:"):
        Renderer("vec3 shade(vec2 p) {\n  return vec3(undefined_name);\n}\n", N).render(VIEW)


def test_texture_lod_inside_the_sample_loop_is_the_one_pixel_lod() -> None:
    # A one-texel checker: level 0 is black and white, every coarser level grey. Where texels
    # are magnified (the bottom rows, ~1.2 px per texel) supersampled `texture()` must pick
    # level 0, as `textureLod(..., 0)` does; per-pixel offsets would inflate the derivatives
    # to several pixels and blend in the grey levels.
    tex = np.zeros((8, 8, 4), dtype=np.uint8)
    tex[..., 3] = 255
    tex[(np.add.outer(np.arange(8), np.arange(8)) % 2) == 0, :3] = 255
    implicit = "uniform sampler2D t;\nvec3 shade(vec2 p) { return texture(t, p / 4.0).rgb; }"
    explicit = "uniform sampler2D t;\nvec3 shade(vec2 p) { return textureLod(t, p / 4.0, 0.0).rgb; }"
    sampling = Sampling("gaussian", 16, seed=2)
    a = Renderer(implicit, N, textures={"t": tex}).render(VIEW, sampling)[:8]
    b = Renderer(explicit, N, textures={"t": tex}).render(VIEW, sampling)[:8]
    assert a.std() > 0.03  # not the grey of a coarse level
    assert np.mean(np.abs(a - b)) < 1e-3  # (per-pixel rotations: 0.024)


def test_a_sampler_without_a_texture_is_a_diagnostic() -> None:
    from bandlimit.diagnostics import BandlimitError

    source = "uniform sampler2D t;\nvec3 shade(vec2 p) { return texture(t, p).rgb; }"
    with pytest.raises(BandlimitError, match="samples t but no texture"):
        Renderer(source, 8).render(VIEW)


def test_glslcanvas_inputs_default_to_the_screen_and_bad_values_are_diagnostics() -> None:
    from bandlimit.diagnostics import BandlimitError

    source = """uniform vec2 u_resolution;
uniform float u_time;
vec3 shade(vec2 p) { return vec3(u_resolution / 1000.0, u_time); }"""
    # screen-space: the fixed 512² screen whatever the render's size (docs/measurement.md)
    image = Renderer(source, (40, 20)).render(VIEW)
    np.testing.assert_allclose(image[0, 0], (0.512, 0.512, 0.0), atol=1e-6)
    with pytest.raises(BandlimitError, match="cannot set uniform u_resolution"):
        Renderer(source, 8, uniforms={"u_resolution": (1.0, 2.0, 3.0)}).render(VIEW)
