"""The objects beside the plane: analytic derivatives, coverage masks, keys, band-limiting on them.

The derivative checks draw the wrapper's own GLSL (`blr_surface`) on every orbit view and
compare its analytic screen derivatives with central differences of the intersection itself,
taken a sixteenth of a pixel either side (float32 on the GPU, so the tolerances are float32's).
Where the surface is not smooth within that step — the ray crosses an occlusion edge (the
hyperboloid's rim in front of its inside) or grazes a silhouette — no difference quotient
approximates a derivative; such pixels (a second difference as large as a quarter of the
first) are left out, and the test bounds how many there are.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from bandlimit.render.geometry import ATTRIBUTES, surface_glsl
from bandlimit.render.groundtruth import GroundTruthCache, cache_key, ground_truth
from bandlimit.render.metrics import coverage_mask, l2_error, score
from bandlimit.render.quad import compile_quad, draw, float_target
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import GEOMETRIES, SCENE, View, scene_for
from bandlimit.render.wrapper import camera_uniforms, fragment_program
from bandlimit.shaders import builtin_path

OBJECTS = [g for g in GEOMETRIES if g != "plane"]
SIZE = 96
STEP = 0.0625  # pixels either side of the centre (float32 rounding is still far below)
# uv's periods on each object (u around the axis, v around the torus' tube): differences
# across the atan seams are wrapped by them
PERIODS = {"sphere": (24.0, 0.0), "hyperboloid": (16.0, 0.0), "torus": (24.0, 8.0)}

PROBE = """
uniform int blr_attr;  // 0: uv, 1: position, 2: normal
uniform int blr_axis;  // 0: x, 1: y
uniform int blr_mode;  // 0: analytic derivative, 1: central difference, 2: value, 3: 2nd difference
vec3 blr_pick(blr_Surface a, int which) {
    return which == 0 ? vec3(a.uv, 0.0) : which == 1 ? a.position : a.normal;
}
vec3 blr_pick_d(blr_Surface a, int which, int axis) {
    if (which == 0) return vec3(axis == 0 ? a.duvdx : a.duvdy, 0.0);
    if (which == 1) return axis == 0 ? a.dpositiondx : a.dpositiondy;
    return axis == 0 ? a.dnormaldx : a.dnormaldy;
}
void main() {
    vec2 s = gl_FragCoord.xy, e = blr_axis == 0 ? vec2(STEP, 0.0) : vec2(0.0, STEP);
    blr_Surface a = blr_surface(blr_ray(s));
    bool hit = blr_hit;
    blr_Surface p = blr_surface(blr_ray(s + e));
    hit = hit && blr_hit;
    blr_Surface m = blr_surface(blr_ray(s - e));
    hit = hit && blr_hit;
    vec3 value = blr_mode == 0 ? blr_pick_d(a, blr_attr, blr_axis)
               : blr_mode == 1 ? blr_pick(p, blr_attr) - blr_pick(m, blr_attr)
               : blr_mode == 2 ? blr_pick(a, blr_attr)
               : blr_pick(p, blr_attr) + blr_pick(m, blr_attr) - 2.0 * blr_pick(a, blr_attr);
    blr_color = vec4(value, hit ? 1.0 : 0.0);
}
""".replace("STEP", repr(STEP))


def _probe(geometry: str, view: View) -> dict[tuple[int, int, int], np.ndarray]:
    """(attribute, axis, mode) -> (SIZE, SIZE, 4) float32 image of the probe."""
    source = "vec3 shade(vec2 p) { return vec3(p, 0.0); }\n"
    quad = compile_quad(fragment_program(source, PROBE, geometry=geometry))  # type: ignore[arg-type]
    target = float_target(SIZE, SIZE)
    quad.set_uniforms(camera_uniforms(view, SIZE, SIZE))
    out = {}
    for attr in range(3):
        for axis in range(2):
            for mode in range(4):
                draw(quad, target, {"blr_attr": attr, "blr_axis": axis, "blr_mode": mode})
                out[attr, axis, mode] = target.read()
    return out


def _wrapped(diff: np.ndarray, geometry: str) -> np.ndarray:
    for c, period in enumerate(PERIODS[geometry]):
        if period:
            diff[..., c] -= period * np.round(diff[..., c] / period)
    return diff


CASES = [(g, which, i) for g in OBJECTS for which, i in (("train", 0), ("validation", 3))]


@pytest.mark.parametrize(("geometry", "which", "index"), CASES)
def test_analytic_derivatives_match_differences_of_the_intersection(
        geometry: str, which: str, index: int) -> None:
    view = scene_for(geometry).views(which)[index]  # type: ignore[arg-type]
    probe = _probe(geometry, view)
    hit = probe[0, 0, 0][..., 3] > 0.5
    assert 0.15 < hit.mean() < 0.9, "the object covers part of the image, not all of it"
    for attr, name in enumerate(("uv", "position", "normal")):
        for axis in range(2):
            analytic = probe[attr, axis, 0][..., :3].astype(np.float64)
            diff = probe[attr, axis, 1][..., :3].astype(np.float64)
            second = probe[attr, axis, 3][..., :3].astype(np.float64)
            if attr == 0:
                diff, second = _wrapped(diff, geometry), _wrapped(second, geometry)
            smooth = (np.linalg.norm(second, axis=-1)
                      <= 0.25 * np.linalg.norm(diff, axis=-1) + 1e-6)
            both = hit & (probe[attr, axis, 1][..., 3] > 0.5) & smooth
            assert both.sum() > 0.95 * hit.sum(), (name, axis, "too few smooth pixels")
            fd = diff / (2 * STEP)
            size = np.linalg.norm(analytic, axis=-1)[both]
            error = np.linalg.norm(fd - analytic, axis=-1)[both]
            scale = np.median(size)
            relative = error / (size + 0.05 * scale)
            assert np.median(relative) < 2e-3, (name, axis)
            assert np.quantile(relative, 0.99) < 0.02, (name, axis)


@pytest.mark.parametrize("geometry", OBJECTS)
def test_normals_are_unit_face_the_eye_and_are_orthogonal_to_the_surface(geometry: str) -> None:
    view = scene_for(geometry).train[1]
    probe = _probe(geometry, view)
    hit = probe[0, 0, 0][..., 3] > 0.5
    n = probe[2, 0, 2][..., :3][hit].astype(np.float64)
    position = probe[1, 0, 2][..., :3][hit].astype(np.float64)
    eye = np.asarray(view.camera(SIZE, SIZE).eye)
    assert np.allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-4)
    assert np.all(np.sum(n * (eye - position), axis=-1) > -1e-4), "normals face the eye"
    for axis in range(2):
        tangent = probe[1, axis, 0][..., :3][hit].astype(np.float64)
        cosine = np.sum(n * tangent, axis=-1) / np.maximum(np.linalg.norm(tangent, axis=-1), 1e-12)
        assert np.quantile(np.abs(cosine), 0.99) < 1e-3, "dP/ds lies in the tangent plane"


def _torus_reference(view: View) -> tuple[np.ndarray, np.ndarray]:
    """Hit mask and first hit point per pixel centre, from numpy's float64 quartic roots."""
    cam = view.camera(SIZE, SIZE)
    eye = np.asarray(cam.eye)
    sy, sx = np.mgrid[0:SIZE, 0:SIZE] + 0.5
    d = (np.asarray(cam.dir0) + sx[..., None] * np.asarray(cam.dirdx)
         + sy[..., None] * np.asarray(cam.dirdy))
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    hit = np.zeros((SIZE, SIZE), dtype=bool)
    point = np.zeros((SIZE, SIZE, 3))
    k = eye @ eye + 1.0 - 0.16  # |e|² + R² − r²
    for i, j in np.ndindex(SIZE, SIZE):
        u = d[i, j]
        b = eye @ u
        roots = np.roots([1.0, 4 * b, 4 * b * b + 2 * k - 4 * (u[:2] @ u[:2]),
                          4 * b * k - 8 * (eye[:2] @ u[:2]), k * k - 4 * (eye[:2] @ eye[:2])])
        real = roots.real[(np.abs(roots.imag) < 1e-9) & (roots.real > 0)]
        if real.size:
            hit[i, j], point[i, j] = True, eye + real.min() * u
    return hit, point


def test_the_torus_matches_a_float64_solution() -> None:
    view = scene_for("torus").validation[0]
    probe = _probe("torus", view)
    hit = probe[0, 0, 0][..., 3] > 0.5
    ref_hit, ref_point = _torus_reference(view)
    # float32 Ferrari loses a few rays that graze the tube (the silhouettes: coverage there
    # is partial and masked anyway)
    assert np.count_nonzero(hit != ref_hit) <= 0.005 * ref_hit.sum()
    both = hit & ref_hit
    error = np.linalg.norm(probe[1, 0, 2][..., :3] - ref_point, axis=-1)[both]
    assert np.quantile(error, 0.995) < 1e-4


CHECKER = builtin_path("checker2").read_text()  # type: ignore[union-attr]
CONSTANT = "vec3 shade(vec2 p) { return vec3(0.5); }\n"


@pytest.mark.parametrize("geometry", OBJECTS)
def test_coverage_is_the_alpha_and_silhouettes_are_masked(geometry: str) -> None:
    view = scene_for(geometry).train[0]
    renderer = Renderer(CONSTANT, 64)
    image = renderer.render(view, Sampling("gaussian", 64, 1))
    assert image.shape == (64, 64, 4)
    coverage = image[..., 3]
    full, partial = coverage >= 1.0, (coverage > 0) & (coverage < 1)
    assert full.any() and partial.any() and (coverage == 0).any()
    # colour over black: a constant shader's value scaled by the covered fraction
    assert np.allclose(image[..., :3], 0.5 * coverage[..., None], atol=1e-5)
    mask = coverage_mask(image)
    assert mask is not None and np.array_equal(mask, full)
    # the mask is a band around the full coverage: no masked pixel touches the background
    centre = renderer.render(view)  # 1 spp: alpha is hit or miss at the pixel centre
    assert set(np.unique(centre[..., 3])) <= {0.0, 1.0}
    assert np.all(centre[..., 3][full] == 1.0)


def test_metrics_score_only_fully_covered_pixels() -> None:
    reference = np.zeros((4, 4, 4), dtype=np.float32)
    reference[..., 3] = 1.0
    reference[0, :, 3] = 0.5  # a silhouette row: not counted
    image = np.zeros((4, 4, 3), dtype=np.float32)
    image[0] = 1.0  # wrong only where the reference is partly covered
    assert score([image], [reference]).l2 == 0.0
    image[1, 0] = (1.0, 0.0, 0.0)
    assert score([image], [reference]).l2 == pytest.approx(1.0 / 12.0)
    assert l2_error(image, reference, coverage_mask(reference)) == pytest.approx(1.0 / 12.0)
    # the plane's references have no coverage: every pixel counts
    assert score([image], [reference[..., :3]]).l2 > score([image], [reference]).l2
    assert coverage_mask(reference[..., :3]) is None
    with pytest.raises(ValueError, match="covers no pixel"):
        coverage_mask(np.zeros((2, 2, 4), dtype=np.float32))


def test_cache_keys_and_view_keys_differ_between_geometries() -> None:
    sampling = Sampling("gaussian", 64, 1)
    keys = {g: cache_key(CHECKER, scene_for(g).train[0], sampling, (64, 64)).name
            for g in GEOMETRIES}
    assert len(set(keys.values())) == len(GEOMETRIES)
    # the same numbers on another geometry are another view
    assert View(10.0, 3.4, geometry="sphere").key() != View(10.0, 3.4, geometry="torus").key()
    # plane keys are what they were before geometries existed (the cache stays valid)
    assert "geometry" not in SCENE.train[0].key()
    assert '"geometry": "sphere"' in scene_for("sphere").train[0].key()
    with pytest.raises(ValueError, match="unknown geometry"):
        View(10.0, 3.0, geometry="cube")  # type: ignore[arg-type]


def test_scene_for_gives_ten_orbit_views_and_the_plane_its_scene() -> None:
    assert scene_for("plane") is SCENE
    for g in OBJECTS:
        scene = scene_for(g)
        assert len(scene.train) == len(scene.validation) == 5
        assert {v.geometry for v in scene.views("all")} == {g}
        assert len({v.key() for v in scene.views("all")}) == 10
        eye = np.asarray(scene.train[0].camera(64, 64).eye)
        assert np.linalg.norm(eye) == pytest.approx(scene.train[0].height)
    for g in GEOMETRIES:  # every geometry has the attribute lookup, the plane too
        text = surface_glsl(g)
        assert "blr_Surface blr_surface(vec3 d)" in text
        assert all(f"{kind} {field};" in text  # declared in blr_Surface with its type
                   for kind, *fields in ATTRIBUTES.values() for field in fields)


def test_checker_on_the_sphere_compiled_beats_one_sample(tmp_path: Path) -> None:
    from bandlimit.compiler import CompileOptions, compile_program
    from bandlimit.front.glsl import load_shader

    path = builtin_path("checker2")
    assert path is not None
    compiled = compile_program(load_shader(path), CompileOptions(as_shade=True)).glsl
    cache = GroundTruthCache(str(tmp_path))
    original, ours = Renderer(CHECKER, 64), Renderer(compiled, 64)
    views = scene_for("sphere").train[:2]
    truth = [ground_truth(original, v, 256, 1, cache=cache) for v in views]
    assert all(t.shape == (64, 64, 4) for t in truth)
    one = score([original.render(v) for v in views], truth).l2
    band = score([ours.render(v) for v in views], truth).l2
    assert band < 0.8 * one, (band, one)
    assert cache.misses == 2
    ground_truth(original, views[0], 256, 1, cache=cache)
    assert cache.hits == 1  # an object's 4-channel truth round-trips through the cache


def test_cli_render_and_eval_take_the_geometry(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    from bandlimit.cli import main

    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "torus.png"
    assert main(["render", "checker2", "--geometry", "torus", "--res", "32", "-o", str(out)]) == 0
    assert out.exists() and "on the torus" in capsys.readouterr().out
    assert main(["eval", "checker2", "--geometry", "hyperboloid", "--res", "32", "--gt-spp", "32",
                 "--frames", "1", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["geometry"] == "hyperboloid"
    assert record["methods"]["16spp"]["l2"] < record["methods"]["1spp"]["l2"]
    with pytest.raises(SystemExit) as exc:
        main(["render", "checker2", "--geometry", "cube", "-o", str(out)])
    assert exc.value.code == 2


def test_the_tune_objective_scores_covered_pixels_as_score_does(tmp_path: Path) -> None:
    from bandlimit.search.objective import Objective

    renderer = Renderer(CHECKER, 32)
    views = scene_for("torus").train[:2]
    truth = [ground_truth(renderer, v, 64, 1, cache=GroundTruthCache(str(tmp_path))) for v in views]
    objective = Objective(renderer, views, truth)
    assert all(m is not None for m in objective.masks)
    images = [renderer.render(v) for v in views]
    expected = score(images, truth)
    assert objective.evaluate([]).per_view == pytest.approx(expected.per_view_l2, rel=1e-5)
    unmasked = np.mean([l2_error(a, b) for a, b in zip(images, truth, strict=True)])
    assert abs(unmasked - expected.l2) > 1e-3  # the mask matters on this view


SOLID_POSITION = "vec3 shade(vec3 p) { return 0.5 + 0.5 * p; }"
NORMAL_MATERIAL = """varying vec3 vNormal;
void main() { gl_FragColor = vec4(0.5 + 0.5 * vNormal, 1.0); }
"""
UV_MATERIAL = """varying vec2 vUv;
void main() { gl_FragColor = vec4(fract(vUv), 0.0, 1.0); }
"""


def test_objects_bind_solid_textures_and_varyings_to_their_surface() -> None:
    # on the unit sphere seen from outside the hit point is its outward normal, and a UV
    # varying is the classic entry's p
    from bandlimit.back.glsl import EmitOptions, emit_program
    from bandlimit.front.glsl import parse_shader

    def shade_form(text: str) -> str:  # as `render` and `eval` draw a shader
        return emit_program(parse_shader(text, "m.frag"), EmitOptions(as_kind="shade"))
    view = scene_for("sphere").train[0]
    position, normal = (Renderer(shade_form(s), 48).render(view)
                        for s in (SOLID_POSITION, NORMAL_MATERIAL))
    covered = position[..., 3] == 1.0
    assert covered.sum() > 500 and np.array_equal(covered, normal[..., 3] == 1.0)
    assert np.allclose(position[covered], normal[covered], atol=1e-4)
    uv = Renderer(shade_form(UV_MATERIAL), 48).render(view)
    classic = Renderer("vec3 shade(vec2 p) { return vec3(fract(p), 0.0); }", 48).render(view)
    assert np.allclose(uv[covered], classic[covered], atol=1e-5)
    for geometry in OBJECTS:  # every object binds all three roles
        Renderer(SOLID_POSITION, 16).render(scene_for(geometry).train[0])
