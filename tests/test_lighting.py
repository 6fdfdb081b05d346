"""Lighting through the normal's footprint (issue 16, item 2; `rewrite/lighting.py`).

The rules against Monte Carlo sampling of the perturbed normal N' = normalize(n + x·a + y·b),
(x, y) ~ N(0, I) the pixel kernel's offsets (σ folded into a and b): the Blinn–Phong lobe for
several exponents, spreads, angles and anisotropies, and the Lambert ramp at the terminator.
Then the emitted GLSL itself on llvmpipe (float32), its corners (σ → 0 gives the original
bit for bit, k up to 1e4), the validator, and what is not a lighting term.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bandlimit.back.glsl import EmitOptions, emit_program, emitted_errors
from bandlimit.compiler import CompileOptions, compile_shader
from bandlimit.front.glsl import parse_shader
from bandlimit.rewrite.lighting import lambert_of_normal, phong_of_normal, specular_of_normal

RNG_SEED = 16
DRAWS = 200_000


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _frame(theta: float, anisotropy: float, spread: float, turn: float) -> tuple[np.ndarray, ...]:
    """A unit normal `theta` from h = e_z, and its σ-scaled screen derivatives: a along the
    tilt, b across it, b shorter by `anisotropy`, the pair turned by `turn` in the tangent plane."""
    n = np.array([np.sin(theta), 0.0, np.cos(theta)])
    t1, t2 = np.array([np.cos(theta), 0.0, -np.sin(theta)]), np.array([0.0, 1.0, 0.0])
    c, s = np.cos(turn), np.sin(turn)
    return n, spread * (c * t1 + s * t2), spread * anisotropy * (-s * t1 + c * t2)


def _sampled(f, n: np.ndarray, a: np.ndarray, b: np.ndarray, rng: np.random.Generator) -> float:
    z = rng.standard_normal((DRAWS, 2))
    return float(np.mean(f(_unit(n + z[:, :1] * a + z[:, 1:] * b))))


H = np.array([0.0, 0.0, 1.0])


@pytest.mark.parametrize("k", [4.0, 32.0, 256.0, 2000.0])
@pytest.mark.parametrize("spread", [0.01, 0.05, 0.15])
def test_lobe_matches_sampling(k: float, spread: float) -> None:
    """Within 4e-3 of the sampled lobe (σ ≤ 0.05; 1e-2 at 0.15, k = 4, where the small-angle
    model is stretched), and at least 10x closer than the original wherever it is off by 0.05."""
    rng = np.random.default_rng(RNG_SEED)
    worst = 0.0
    lobe = lambda m: np.maximum(m @ H, 0.0) ** k  # noqa: E731
    for theta in np.linspace(0.0, 3.0 / np.sqrt(k) + 2.0 * spread, 4):
        for anisotropy, turn in ((1.0, 0.0), (0.3, 0.8)):
            n, a, b = _frame(theta, anisotropy, spread, turn)
            truth = _sampled(lobe, n, a, b, rng)
            ours = float(specular_of_normal(n, a, b, H, k))
            plain = float(max(n @ H, 0.0) ** k)
            worst = max(worst, abs(ours - truth))
            if abs(plain - truth) > 0.05:
                assert abs(ours - truth) < 0.1 * abs(plain - truth), (theta, anisotropy, turn)
    assert worst < (1e-2 if spread > 0.1 else 4e-3), worst


def test_the_lobe_at_a_sharp_highlight_is_its_energy_spread() -> None:
    """k = 2000 under σ = 0.05: the sampled peak is far below 1 (the aliasing: one sample sees
    1 or ~0), and the form finds it."""
    rng = np.random.default_rng(RNG_SEED)
    n, a, b = _frame(0.0, 1.0, 0.05, 0.0)
    truth = _sampled(lambda m: np.maximum(m @ H, 0.0) ** 2000.0, n, a, b, rng)
    assert truth < 0.2  # 1 / (1 + kσ²) = 1/6
    assert abs(float(specular_of_normal(n, a, b, H, 2000.0)) - truth) < 1e-3


@pytest.mark.parametrize("k", [16.0, 300.0])
def test_phong_lobe_matches_sampling(k: float) -> None:
    """Phong's `max(dot(reflect(-l, n), v), 0)^k`: the reflected direction spreads about twice
    as fast as the normal; the form over it is within 4e-3 of sampling (σ ≤ 0.03) and at least
    10x closer than the original where that is off by 0.05."""
    rng = np.random.default_rng(RNG_SEED)
    light = _unit(np.array([0.3, 0.2, 1.0]))
    view = _unit(np.array([-0.2, 0.1, 1.0]))
    lobe = lambda m: np.maximum(  # noqa: E731
        (-light - 2.0 * (m @ -light)[:, None] * m) @ view, 0.0) ** k
    ideal = _unit(light + view)  # the normal that reflects the light into the eye
    for spread in (0.01, 0.03):
        for theta in np.linspace(0.0, 1.5 / np.sqrt(k) + spread, 4):
            for anisotropy, turn in ((1.0, 0.0), (0.3, 0.7)):
                n, a, b = _frame(theta, anisotropy, spread, turn)
                n, a, b = (_rotate_to(v, ideal) for v in (n, a, b))
                truth = _sampled(lobe, n, a, b, rng)
                ours = float(phong_of_normal(n, a, b, -light, view, k))
                plain = float(max((-light - 2.0 * (n @ -light) * n) @ view, 0.0) ** k)
                assert abs(ours - truth) < 4e-3, (spread, theta, ours, truth)
                if abs(plain - truth) > 0.05:
                    assert abs(ours - truth) < 0.1 * abs(plain - truth)


def _rotate_to(v: np.ndarray, target: np.ndarray) -> np.ndarray:
    """`v` under the rotation taking e_z to the unit `target` (Rodrigues)."""
    axis = np.cross([0.0, 0.0, 1.0], target)
    s, c = np.linalg.norm(axis), target[2]
    if s < 1e-12:
        return v
    k = axis / s
    return v * c + np.cross(k, v) * s + k * (k @ v) * (1.0 - c)


@pytest.mark.parametrize("spread", [0.02, 0.1, 0.3])
def test_lambert_ramp_matches_sampling_at_the_terminator(spread: float) -> None:
    rng = np.random.default_rng(RNG_SEED)
    worst, plain_worst = 0.0, 0.0
    ramp = lambda m: np.maximum(m @ H, 0.0)  # noqa: E731
    for theta in np.linspace(np.pi / 2 - 0.4, np.pi / 2 + 0.4, 9):
        n, a, b = _frame(theta, 0.5, spread, 0.3)
        truth = _sampled(ramp, n, a, b, rng)
        worst = max(worst, abs(float(lambert_of_normal(n, a, b, H)) - truth))
        plain_worst = max(plain_worst, abs(max(n @ H, 0.0) - truth))
    assert worst < {0.02: 3e-4, 0.1: 2e-3, 0.3: 2e-2}[spread], worst
    assert worst < 0.25 * plain_worst


MATERIAL = """in vec3 vNormal;
uniform float shininess;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(vec3(0.3, 0.4, 0.87));
    vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
    float diff = clamp(dot(n, l), 0.0, 1.0);
    float spec = pow(max(dot(h, n), 0.0), shininess);
    float phong = pow(clamp(dot(reflect(-l, n), vec3(0.0, 0.0, 1.0)), 0.0, 1.0), 40.0);
    float dim = pow(max(0.0, dot(vec3(0.1, 0.5, 0.75), n)), 60.0);  // a non-unit h
    fragColor = vec4(0.1 + 0.6 * diff + spec, dim, 0.0, phong);
}
"""


def test_a_lit_material_compiles_to_lighting_sites_and_validates() -> None:
    result = compile_shader(MATERIAL, "m.glsl")
    assert [(s.kind, s.rule) for s in result.sites] == [("lighting", "lambert")] + [
        ("lighting", "specular")] * 3
    assert all(s.chosen for s in result.sites)
    # the helper's comment and definition, and one call per lobe
    assert result.glsl.count("bl_specular(") == 5 and "bl_max(" in result.glsl
    assert emitted_errors(result.glsl, result.program) == []
    assert compile_shader(MATERIAL, "m.glsl", CompileOptions(target="es300")).glsl.count(
        "bl_specular(") >= 2  # the definition and the call


def test_what_is_not_a_lighting_term_is_left_to_the_other_rules() -> None:
    """A ramp of a non-unit vector, a lobe over a varying half-vector and a lobe of the plane's
    coordinate have no lighting site; a shader without a normal compiles as before."""
    source = """in vec3 vNormal;
uniform vec3 u;
out vec4 fragColor;
void main() {
    float a = max(dot(vNormal, vec3(0.0, 0.0, 1.0)), 0.0);
    float b = pow(max(dot(normalize(vNormal), normalize(vNormal + u)), 0.0), 30.0);
    fragColor = vec4(a, b, 0.0, 1.0);
}
"""
    result = compile_shader(source, "n.glsl")
    assert all(s.kind != "lighting" for s in result.sites), result.sites
    plane = "vec3 shade(vec2 p) { return vec3(pow(max(p.x, 0.0), 40.0)); }\n"
    assert all(s.kind != "lighting" for s in compile_shader(plane, "p.glsl").sites)


# -- the emitted GLSL in float32 -----------------------------------------------------------------
def _rendered(source: str, rows: np.ndarray, replaced: bool = True) -> np.ndarray:
    """shade_bl(n, a, b) of compiled `source` per row of `rows` (n, a, b), on llvmpipe;
    not `replaced`: the original's (no site replaced)."""
    from bandlimit.render.context import gl_context
    from bandlimit.render.quad import FloatTarget, compile_quad, draw

    result = compile_shader(source, "m.glsl", CompileOptions(
        as_shade=True, sites="all" if replaced else "none"))
    count = len(rows)
    data = np.zeros((3, count, 4), np.float32)
    data[:, :, :3] = np.transpose(rows, (1, 0, 2))
    ctx = gl_context()
    tex = ctx.texture((count, 3), 4, data=np.ascontiguousarray(data).tobytes(), dtype="f4")
    out = ctx.texture((count, 1), 4, dtype="f4")
    target = FloatTarget(ctx.framebuffer(color_attachments=[out]), count, 1)
    tex.use(0)
    fragment = ("#version 330\nuniform sampler2D bl_data;\n"
                "out vec4 bl_out;\n" + result.glsl + "\nvoid main() {\n"
                "    int i = int(gl_FragCoord.x);\n"
                "    vec3 n = texelFetch(bl_data, ivec2(i, 0), 0).xyz;\n"
                "    vec3 a = texelFetch(bl_data, ivec2(i, 1), 0).xyz;\n"
                "    vec3 b = texelFetch(bl_data, ivec2(i, 2), 0).xyz;\n"
                "    bl_out = shade_bl(n, a, b);\n}\n")
    draw(compile_quad(fragment), target, {"bl_data": 0, "shininess": SHININESS})
    return target.read()[0].astype(np.float64)


SHININESS = 1500.0
LIGHT = _unit(np.array([0.3, 0.4, 0.87]))
HALF = _unit(LIGHT + np.array([0.0, 0.0, 1.0]))


def _expected(n: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    diff = lambert_of_normal(n, a, b, LIGHT)
    spec = np.maximum(specular_of_normal(n, a, b, HALF, SHININESS), 0.0)
    phong = phong_of_normal(n, a, b, -LIGHT, np.array([0.0, 0.0, 1.0]), 40.0)
    dim_h = np.array([0.1, 0.5, 0.75])
    dim = np.linalg.norm(dim_h) ** 60.0 * specular_of_normal(n, a, b, _unit(dim_h), 60.0)
    return np.stack([np.clip(0.1 + 0.6 * diff, 0.0, None) + spec, np.maximum(dim, 0.0),
                     np.clip(phong, 0.0, 1.0)], -1)


def _tangent(n: np.ndarray, v: np.ndarray) -> np.ndarray:
    return v - n * np.sum(n * v, axis=-1, keepdims=True)


def test_emitted_glsl_is_the_form_in_float32() -> None:
    """The emitted shade_bl, fed unit normals and tangent derivatives (as the sphere gives), is
    the float64 form within 2e-4 relative, around the highlight and across the terminator."""
    rng = np.random.default_rng(5)
    count = 256
    near = _unit(HALF + rng.normal(0.0, 0.04, (count // 2, 3)))
    anywhere = _unit(rng.normal(0.0, 1.0, (count // 2, 3)))
    n = np.concatenate([near, anywhere])
    spread = 10.0 ** rng.uniform(-3.0, -0.7, (count, 1))
    a = _tangent(n, rng.normal(0.0, 1.0, (count, 3))) * spread
    b = _tangent(n, rng.normal(0.0, 1.0, (count, 3))) * spread
    got = _rendered(MATERIAL, np.stack([n, a, b], axis=1))
    want = _expected(n, a, b)
    assert np.isfinite(got).all()
    err = np.abs(got[:, [0, 1, 3]] - want) / np.maximum(1.0, np.abs(want))
    assert err.max() < 2e-4, (err.max(), n[np.argmax(err)])


def test_float32_corners_give_the_original() -> None:
    """σ = 0 (a flat patch) is the original bit for bit (the lobe's det is 1 and q 1; the
    ramp's width 0), at the lobe's centre (r = 0) too — to float rounding for a non-unit h,
    which is |h|^k·(n·ĥ)^k there; for a huge spread the value stays finite and within the
    original's range."""
    n = np.array([HALF, _unit(HALF + [0.01, 0.0, 0.0]), _unit(HALF + [0.0, 1e-4, 0.0]),
                  _unit([1.0, 0.0, 0.0]), _unit(LIGHT * [1.0, 1.0, -1.0])])
    zero = np.zeros_like(n)
    rows = np.stack([n, zero, zero], axis=1)
    ours, original = _rendered(MATERIAL, rows), _rendered(MATERIAL, rows, replaced=False)
    assert np.array_equal(ours[:, [0, 2, 3]], original[:, [0, 2, 3]])
    assert np.allclose(ours[:, 1], original[:, 1], rtol=1e-5, atol=1e-12)
    a = np.array([_tangent(v[None], np.array([[0.0, 1.0, 0.0]]))[0] for v in n]) * 1e3
    wide = _rendered(MATERIAL, np.stack([n, a, np.zeros_like(a)], axis=1))
    assert np.isfinite(wide).all() and (wide[:, 0] >= 0.1).all() and (wide[:, 0] <= 1.71).all()
    assert (wide[:, [1, 3]] >= 0.0).all() and (wide[:, [1, 3]] <= 1.0).all()


def test_plane_normal_has_no_footprint_and_changes_nothing() -> None:
    """On the plane the normal is constant (derivatives 0): the output is the original there."""
    n = np.tile(np.array([[0.0, 0.0, 1.0]]), (4, 1))
    zero = np.zeros_like(n)
    got = _rendered(MATERIAL, np.stack([n, zero, zero], axis=1))
    want = 0.1 + 0.6 * max(LIGHT[2], 0.0) + max(HALF[2], 0.0) ** SHININESS
    assert np.allclose(got[:, 0], want, rtol=1e-6)
    mirrored = -LIGHT - 2.0 * (n[0] @ -LIGHT) * n[0]
    assert np.allclose(got[:, 3], min(max(mirrored[2], 0.0), 1.0) ** 40.0, rtol=1e-5)


INPUTS = Path(__file__).resolve().parent / "inputs"


def test_a_bump_mapped_normal_keeps_its_own_sites() -> None:
    """A normal built from a procedural height's gradient (tests/inputs/lit_bumpy.glsl): the
    lobes and ramps are lighting sites, and the bump's sin/cos and products stay candidates
    (the band-limited bump is the mean normal); no dead max site under a lobe."""
    result = compile_shader((INPUTS / "lit_bumpy.glsl").read_text(), "lit_bumpy.glsl")
    rules = [s.rule for s in result.sites]
    assert rules.count("specular") == 3 and rules.count("lambert") == 3
    assert {"sin", "cos"} <= set(rules) and "max" not in rules
    assert emitted_errors(result.glsl, result.program) == []


@pytest.mark.slow
def test_glossy_sphere_beats_one_sample_against_ground_truth(tmp_path: Path) -> None:
    """On the sphere (vNormal bound to the surface normal and its analytic derivatives), the
    compiled glossy material is closer to a 256-spp ground truth than one sample per pixel is,
    by more than half (docs/builtins.md measures it at 128²)."""
    from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
    from bandlimit.render.metrics import score
    from bandlimit.render.sampling import Renderer
    from bandlimit.render.scene import scene_for

    source = (INPUTS / "lit_glossy.glsl").read_text()
    plain = emit_program(parse_shader(source, "lit_glossy.glsl"), EmitOptions(as_kind="shade"))
    compiled = compile_shader(source, "lit_glossy.glsl", CompileOptions(as_shade=True)).glsl
    original, ours = Renderer(plain, 48), Renderer(compiled, 48)
    views = scene_for("sphere").train[:2]
    cache = GroundTruthCache(str(tmp_path))
    truth = [ground_truth(original, v, 256, 1, cache=cache) for v in views]
    one = score([original.render(v) for v in views], truth).l2
    band = score([ours.render(v) for v in views], truth).l2
    assert band < 0.5 * one, (band, one)


def test_a_lit_normal_is_verified_on_the_sphere() -> None:
    """On the plane a normal is constant and verification could see nothing (every lighting
    site would be dropped as no better); a program band-limited over a normal is verified on
    the sphere, a UV one on the plane as before."""
    from bandlimit.search.verify import verification_geometry

    lit = parse_shader((INPUTS / "lit_glossy.glsl").read_text(), "lit_glossy.glsl")
    assert verification_geometry(lit) == "sphere"
    uv = parse_shader("in vec2 vUv;\nout vec4 c;\nvoid main() { c = vec4(fract(vUv * 8.0), 0.0, "
                      "1.0); }\n", "uv.glsl")
    assert verification_geometry(uv) == "plane"


@pytest.mark.slow
def test_default_compile_keeps_the_lighting_sites_that_verification_measures() -> None:
    from bandlimit.search.verify import verified_compile

    program = parse_shader((INPUTS / "lit_glossy.glsl").read_text(), "lit_glossy.glsl")
    verified = verified_compile(program)
    assert verified.verified and verified.options.geometry == "sphere"
    kept = [s for s in verified.result.sites if s.chosen]
    assert len(kept) >= 10 and all(s.kind == "lighting" for s in kept)
    assert verified.verdict is not None
    assert "bl_specular(" in verified.glsl
