"""Triangle meshes from OBJ files (issue 16, item 3): reading, rasterising, coverage, keys.

A one-quad mesh on z = 0 with uv = (x, y) is a patch of the plane: seen through the same
camera (the plane view whose eye and axes are the orbit view's), its pixels must be the
plane's, with the same analytic derivatives. The shipped torus knot's analytic derivatives
are checked against differences of neighbouring pixels' uv on the same triangle.
"""

from __future__ import annotations

import math
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from bandlimit.cli import main
from bandlimit.diagnostics import BandlimitError
from bandlimit.render.groundtruth import GroundTruthCache, cache_key, ground_truth
from bandlimit.render.mesh import load_mesh, read_obj
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import View, is_mesh, scene_for

ROOT = Path(__file__).resolve().parent.parent
KNOT = ROOT / "src/bandlimit/shaders/meshes/torusknot.obj"
A = 1 / math.sqrt(2)  # the quad's half side: a unit bounding sphere, so it is not rescaled
QUAD = (f"v {-A} {-A} 0\nv {A} {-A} 0\nv {A} {A} 0\nv {-A} {A} 0\n"
        f"vt {-A} {-A}\nvt {A} {-A}\nvt {A} {A}\nvt {-A} {A}\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1 4/4/1\n")
SMOOTH = ("vec3 shade(vec2 p) "
          "{ return vec3(0.5 + 0.5 * sin(4.0 * p.x), 0.5 + 0.4 * cos(3.0 * p.y), 0.3); }\n")
DERIVS = ("vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) "
          "{ return vec3(dpdx.x, dpdx.y + 2.0 * dpdy.x, dpdy.y); }\n")


@pytest.fixture()
def quad(tmp_path: Path) -> str:
    path = tmp_path / "quad.obj"
    path.write_text(QUAD)
    return str(path)


# -- reading -----------------------------------------------------------------------------------

def test_a_quad_is_two_triangles_with_its_attributes() -> None:
    mesh = read_obj(QUAD)
    assert mesh.triangles == 2
    assert np.allclose(np.abs(mesh.positions[..., :2]), A, atol=1e-6)  # not moved or scaled
    assert np.allclose(mesh.uvs, mesh.positions[..., :2], atol=1e-6)
    assert np.allclose(mesh.normals, (0.0, 0.0, 1.0))


def test_negative_indices_missing_normals_and_normalisation() -> None:
    text = "v 10 0 0\nv 12 0 0\nv 10 2 0\nv 10 0 2\nvt 0 0\nvt 1 0\nvt 0 1\n" \
           "f -4/1 -3/2 -2/3\nf 1/1 2/2 4/3\n"
    mesh = read_obj(text)
    assert mesh.triangles == 2
    radius = np.linalg.norm(mesh.positions.reshape(-1, 3), axis=1).max()
    assert radius == pytest.approx(1.0, rel=1e-6)  # centred, unit bounding sphere
    # smooth normals: vertex 1 is shared by both faces, so its normal is their mean
    n0 = mesh.normals[0, 0]
    assert np.linalg.norm(n0) == pytest.approx(1.0, rel=1e-6)
    assert n0[2] > 0.5 and n0[1] < -0.5  # between +z (face 1) and -y (face 2)


@pytest.mark.parametrize(("text", "where", "message"), [
    ("v 0 0 0\nv 1 0 x\n", (2, 7), "'x' is not a number"),
    ("v 0 0\n", (1, 1), "'v' takes 3 to 4 numbers, not 2"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 4/1\n", (5, 11), "v index 4 is out of range"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 0/1\n", (5, 11), "v index 0 is out of range"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1 2 3\n", (5, 3), "has no texture coordinate"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1\n", (5, 1), "at least 3 corners"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1/1 2/1 3/1\n", (5, 3), "vn index 1 is out of"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1 3/1\n", (6, 1),
     "normals for some corners"),
    ("v 0 0 0\ncurv 0 1\n", (2, 1), "unknown OBJ statement 'curv'"),
    ("v 0 0 nan\n", (1, 7), "not a finite number"),
])
def test_bad_obj_is_a_diagnostic_at_its_field(text: str, where: tuple[int, int],
                                              message: str) -> None:
    with pytest.raises(BandlimitError) as err:
        read_obj(text, "bad.obj")
    d = err.value.diagnostics[0]
    assert message in d.message
    assert d.span is not None and (d.span.line, d.span.col) == where
    assert d.render().startswith(f"bad.obj:{where[0]}:{where[1]}: error:")


def test_a_mesh_without_faces_or_area_is_an_error() -> None:
    with pytest.raises(BandlimitError, match="no faces"):
        read_obj("v 0 0 0\n# nothing else\n")
    with pytest.raises(BandlimitError, match="zero area"):
        read_obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nvt 0 0\nf 1/1 2/1 3/1\n")


def test_cli_bad_obj_is_exit_2_at_file_line_col(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 7/1\n")
    code = main(["render", "checker2", "--geometry", str(bad), "--res", "16",
                 "-o", str(tmp_path / "x.png")])
    assert code == 2
    assert f"{bad}:5:11: error: '7/1': v index 7 is out of range" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["render", "checker2", "--geometry", str(tmp_path / "none.obj"), "-o", "x.png"])
    assert exc.value.code == 2


def test_the_shipped_mesh_is_small_and_regenerates_identically() -> None:
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import make_mesh
    finally:
        sys.path.pop(0)
    assert make_mesh.torus_knot(96, 12) == KNOT.read_text()
    mesh = load_mesh(str(KNOT))
    assert mesh.triangles == 2304
    assert np.allclose(np.linalg.norm(mesh.normals, axis=-1), 1.0, atol=1e-5)


# -- drawing -----------------------------------------------------------------------------------

def _plane_twin(view: View) -> View:
    """The plane view with `view`'s orbit camera: same eye, forward, right and up."""
    yaw, pitch = math.radians(view.yaw_deg), math.radians(view.pitch_deg)
    ground = view.height * math.cos(pitch)
    return View(yaw_deg=view.yaw_deg + 180.0, height=view.height * math.sin(pitch),
                pitch_deg=view.pitch_deg, fov_deg=view.fov_deg,
                origin=(ground * math.cos(yaw), ground * math.sin(yaw)))


def test_a_one_quad_mesh_draws_the_plane_patch(quad: str) -> None:
    view = scene_for(quad).train[1]
    twin = _plane_twin(view)
    for a, b in zip(view.camera(64, 64).__dict__.values(), twin.camera(64, 64).__dict__.values(),
                    strict=True):
        assert np.allclose(a, b, atol=1e-9)
    for source in (SMOOTH, DERIVS):
        mesh = Renderer(source, 64).render(view)
        plane = Renderer(source, 64).render(twin)
        inside = mesh[..., 3] == 1.0
        assert 300 < inside.sum() < 64 * 64 - 300  # the quad covers part of the image
        assert np.allclose(mesh[inside][:, :3], plane[inside], atol=2e-4, rtol=1e-3), source
        assert np.all(mesh[~inside] == 0.0)  # nothing drawn off the mesh


def test_coverage_is_alpha_and_the_truth_is_cached_per_mesh(quad: str, tmp_path: Path) -> None:
    view = scene_for(quad).train[0]
    renderer = Renderer("vec3 shade(vec2 p) { return vec3(0.5); }\n", 48)
    centre = renderer.render(view)
    assert set(np.unique(centre[..., 3])) == {0.0, 1.0}
    cache = GroundTruthCache(tmp_path / "gt")
    truth = ground_truth(renderer, view, 64, 1, cache=cache)
    coverage = truth[..., 3]
    assert ((coverage > 0) & (coverage < 1)).any() and (coverage == 1).any()
    assert np.allclose(truth[..., :3], 0.5 * coverage[..., None], atol=1e-5)
    # the jittered samples cover about the centre samples' area
    assert coverage.sum() == pytest.approx(centre[..., 3].sum(), rel=0.05)
    ground_truth(renderer, view, 64, 1, cache=cache)
    assert (cache.misses, cache.hits) == (1, 1)


def test_keys_hold_the_mesh_content_not_its_path(quad: str, tmp_path: Path) -> None:
    moved = tmp_path / "elsewhere.obj"
    shutil.copy(quad, moved)
    views = [scene_for(g).train[0] for g in (quad, str(moved))]
    assert views[0].key() == views[1].key() and "mesh:" in views[0].key()
    assert quad not in views[0].key()
    sampling = Sampling("gaussian", 64, 1)
    assert cache_key("x", views[0], sampling, (8, 8)) == cache_key("x", views[1], sampling, (8, 8))
    sphere = View(views[0].yaw_deg, views[0].height, views[0].pitch_deg, geometry="sphere")
    assert sphere.key() != views[0].key()
    moved.write_text(QUAD.replace("vn 0 0 1", "vn 0 0.1 1"))  # edited: another geometry
    assert scene_for(str(moved)).train[0].key() != views[0].key()
    assert is_mesh("a/B.OBJ") and not is_mesh("torus")


def test_knot_derivatives_match_pixel_differences_on_a_triangle() -> None:
    view = scene_for(str(KNOT)).train[1]
    # uv and the triangle drawn (gl_PrimitiveID: this is the fragment stage of the mesh draw)
    p = Renderer("vec3 shade(vec2 p) { return vec3(p, float(gl_PrimitiveID)); }\n",
                 96).render(view)
    d = Renderer("vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) { return vec3(dpdx, 0.0); }\n",
                 96).render(view)
    right = np.roll(p, -1, axis=1)
    difference = right[..., :2] - p[..., :2]
    analytic = 0.5 * (d[..., :2] + np.roll(d, -1, axis=1)[..., :2])
    same = (p[..., 3] == 1) & (right[..., 3] == 1) & (right[..., 2] == p[..., 2])
    assert same.sum() > 300
    # on one triangle the uv is a projective map of s: the mean of the end derivatives is the
    # difference up to its curvature over one pixel (tiny here) and float32 rounding
    error = np.abs(difference - analytic).max(-1)[same]
    assert np.percentile(error / np.abs(analytic).max(-1)[same], 99) < 2e-3
    assert error.max() < 1e-4 + 0.01 * np.abs(analytic).max()


def test_cli_render_takes_a_mesh(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                 capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "knot.png"
    assert main(["render", "checker2", "--geometry", str(KNOT), "--res", "24", "--spp", "4",
                 "-o", str(out)]) == 0
    assert out.exists() and "torusknot.obj" in capsys.readouterr().out


@pytest.mark.slow
def test_a_three_material_on_the_knot_beats_one_sample(tmp_path: Path) -> None:
    from bandlimit.back.glsl import EmitOptions, emit_program
    from bandlimit.compiler import compile_program
    from bandlimit.front.glsl import parse_shader
    from bandlimit.render.evaluate import evaluate

    text = ("varying vec2 vUv;\nvoid main() {\n    vec2 q = vUv * vec2(96.0, 12.0);\n"
            "    float c = mod(floor(q.x) + floor(q.y), 2.0);\n"
            "    gl_FragColor = vec4(vec3(c), 1.0);\n}\n")
    program = parse_shader(text, "checker.glsl")
    result = evaluate(emit_program(program, EmitOptions(as_kind="shade")),
                      compile_program(program).glsl, resolution=48, gt_spp=64,
                      scene=scene_for(str(KNOT)), cache=GroundTruthCache(tmp_path),
                      progress=False, timing_resolution=None, frames=1)
    methods = result.methods
    assert result.geometry == str(KNOT)
    assert methods["bandlimited"].l2 < 0.7 * methods["1spp"].l2


def test_the_projection_puts_a_ray_point_at_its_window_position_plus_the_jitter() -> None:
    from bandlimit.render.mesh import projection

    view = scene_for(str(KNOT)).validation[2]
    camera = view.camera(40, 30)
    rng = np.random.default_rng(3)
    for _ in range(20):
        s, jitter = rng.uniform(0, 40, 2), tuple(rng.normal(size=2))
        d = np.asarray(camera.dir0) + s[0] * np.asarray(camera.dirdx) + s[1] * np.asarray(
            camera.dirdy)
        depth = rng.uniform(-0.9, 0.9) + np.linalg.norm(camera.eye)  # inside the unit ball's slab
        clip = projection(camera, 40, 30, jitter) @ np.append(np.asarray(camera.eye) + depth * d, 1)
        ndc = clip[:3] / clip[3]
        window = ((ndc[0] + 1) * 20, (ndc[1] + 1) * 15)
        assert np.allclose(window, s + np.asarray(jitter), atol=1e-9)
        assert -1 < ndc[2] < 1 and clip[3] == pytest.approx(depth)  # w: depth along the axis


def test_the_shipped_mesh_is_found_by_name(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import argparse

    from bandlimit.cli.arguments import add_geometry

    parser = argparse.ArgumentParser()
    add_geometry(parser)
    monkeypatch.chdir(tmp_path)  # no torusknot.obj here
    assert Path(parser.parse_args(["--geometry", "torusknot.obj"]).geometry) == KNOT
    assert parser.parse_args(["--geometry", "torus"]).geometry == "torus"


def test_varyings_bind_to_the_mesh_attributes(quad: str) -> None:
    from bandlimit.back.glsl import EmitOptions, emit_program
    from bandlimit.front.glsl import parse_shader

    text = ("varying vec2 vUv;\nvarying vec3 vPosition;\nvarying vec3 vNormal;\n"
            "void main() {\n    gl_FragColor = vec4(vPosition.xy - vUv + 0.5,"
            " 0.5 + 0.5 * normalize(vNormal).z, 1.0);\n}\n")
    shade = emit_program(parse_shader(text, "m.glsl"), EmitOptions(as_kind="shade"))
    image = Renderer(shade, 48).render(scene_for(quad).train[2])
    inside = image[..., 3] == 1.0
    assert inside.sum() > 100
    # on the quad the position is (x, y, 0) = (uv, 0) and the normal +z, towards the eye
    assert np.allclose(image[inside][:, :3], (0.5, 0.5, 1.0), atol=1e-4)


def test_the_viewer_refuses_a_mesh_with_exit_2(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["view", "checker2", "--geometry", str(KNOT), "-o", str(tmp_path / "v.html")])
    assert code == 2 and "the viewer cannot draw a mesh" in capsys.readouterr().err
    assert not (tmp_path / "v.html").exists()
