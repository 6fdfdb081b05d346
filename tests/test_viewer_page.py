"""The viewer page in the system Chromium (headless, WebGL2 on SwiftShader), driven by playwright.

Its panes are compared pixel by pixel with moderngl renders (llvmpipe) of the same view and
shader: the page must draw what the renderer measures. `chromium()` and `open_page()` live in
`bandlimit.report.browser` (shared with the report's browser test and the three.js check).
"""

from __future__ import annotations

import base64
import math
from collections.abc import Iterator
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import BrowserContext, Page

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.images import to_8bit
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE, View, footprint
from bandlimit.report.browser import OpenPage, chromium, open_page
from bandlimit.report.viewer import ViewerOptions, write_viewer
from bandlimit.shaders import builtin_path

RES = 256
pytestmark = pytest.mark.slow  # a browser start and software WebGL: seconds per test module


def read_pane(page: Page, pane: str) -> np.ndarray:
    """A pane's RGB bytes, (RES, RES, 3) int, row 0 at the bottom (readPixels order)."""
    raw = base64.b64decode(page.evaluate("id => window.bandlimit.readPixels(id)", pane))
    return np.frombuffer(raw, dtype=np.uint8).reshape(RES, RES, 4)[..., :3].astype(int)


def moderngl_pane(source: str, view: View, sampling: Sampling = Sampling()) -> np.ndarray:
    """The renderer's image of the same view as 8-bit RGB, row 0 at the bottom."""
    return to_8bit(Renderer(source, RES).render(view, sampling), bottom_up=False).astype(int)


def set_view(page: Page, view: View) -> None:
    page.evaluate("v => window.bandlimit.setView(v)", asdict(view))


@pytest.fixture(scope="module")
def checker2() -> dict[str, str]:
    program = load_shader(builtin_path("checker2"))
    return {"original": emit_program(program, EmitOptions(target="es300", as_kind="shade")),
            "ours": compile_program(program, CompileOptions(target="es300", as_shade=True)).glsl}


@pytest.fixture(scope="module")
def browser() -> Iterator[BrowserContext]:
    with chromium() as context:
        yield context


@pytest.fixture(scope="module")
def viewer(browser: BrowserContext, tmp_path_factory: pytest.TempPathFactory) -> Iterator[OpenPage]:
    path = write_viewer(builtin_path("checker2"), tmp_path_factory.mktemp("view") / "checker2.html")
    opened = open_page(browser, path)
    opened.page.wait_for_function("window.bandlimit && window.bandlimit.ready && window.bandlimit.frames >= 3")
    yield opened
    opened.page.close()


def test_page_draws_frames_without_errors(viewer: OpenPage) -> None:
    page = viewer.page
    assert page.evaluate("window.bandlimit.panes()") == ["original", "ours", "supersampled"]
    assert page.evaluate("window.bandlimit.errors") == []
    assert viewer.problems() == []
    renderer = page.evaluate("""() => { const gl = document.createElement('canvas').getContext('webgl2');
        const ext = gl.getExtension('WEBGL_debug_renderer_info');
        return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER); }""")
    assert "SwiftShader" in renderer  # WebGL2 really runs, on the flags of DESIGN §7


def test_camera_is_the_scene_camera(viewer: OpenPage) -> None:
    """The page's port of View.camera gives the renderer's uniforms for all ten views."""
    views = SCENE.views("all")
    assert viewer.page.evaluate("window.bandlimit.scene.views") == [
        {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(view).items()} for view in views]
    for view in views:
        js = viewer.page.evaluate("([v, w, h]) => window.bandlimit.camera(v, w, h)", [asdict(view), RES, RES])
        cam = view.camera(RES, RES)
        for name in ("eye", "dir0", "dirdx", "dirdy"):
            ours, theirs = np.array(js[name]), np.array(getattr(cam, name))
            np.testing.assert_allclose(ours, theirs, rtol=1e-14, atol=1e-16)
            # what reaches the GPU: float32 uniforms, identical
            assert np.array_equal(ours.astype(np.float32), theirs.astype(np.float32)), (view, name)


@pytest.mark.parametrize("k", [0, 7])
def test_bandlimited_pane_matches_moderngl(viewer: OpenPage, checker2: dict[str, str], k: int) -> None:
    view = SCENE.views("all")[k]
    set_view(viewer.page, view)
    web, ref = read_pane(viewer.page, "ours"), moderngl_pane(checker2["ours"], view)
    assert ref.std() > 20  # a real image: the checkerboard's bottom rows, grey at the top
    assert np.abs(web - ref).mean() <= 2.0
    assert viewer.problems() == []


@pytest.mark.parametrize("k", [0, 7])
def test_aliased_pane_matches_where_magnified(viewer: OpenPage, checker2: dict[str, str], k: int) -> None:
    """At 1 spp the minified rows are aliasing noise, where an ulp flips a pixel; where the
    pattern is resolved (≥ 2 pixels per period) the pane must be the renderer's image."""
    view = SCENE.views("all")[k]
    set_view(viewer.page, view)
    web, ref = read_pane(viewer.page, "original"), moderngl_pane(checker2["original"], view)
    resolved = footprint(view, RES, RES) <= 0.5
    assert resolved.sum() > RES * RES // 5
    assert np.abs(web - ref)[resolved].mean() <= 2.0
    assert np.unique(ref[resolved]).size >= 2  # black and white squares, not one colour


def test_supersampled_pane_draws_the_renderers_samples(viewer: OpenPage, checker2: dict[str, str]) -> None:
    """The 16-spp pane uses the renderer's offset table and per-quad rotation hash."""
    view = SCENE.train[0]
    set_view(viewer.page, view)
    viewer.page.evaluate("window.bandlimit.setSpp(16)")
    web = read_pane(viewer.page, "supersampled")
    ref = moderngl_pane(checker2["original"], view, Sampling("gaussian", 16, 0))
    other_seed = moderngl_pane(checker2["original"], view, Sampling("gaussian", 16, 5))
    assert np.abs(web - ref).mean() <= 2.0
    assert np.abs(other_seed - ref).mean() > 10.0  # the match is the samples, not just the mean


def test_controls_turn_zoom_and_play(viewer: OpenPage) -> None:
    page = viewer.page
    set_view(page, SCENE.train[0])
    box = page.locator("#pane-ours").bounding_box()
    assert box is not None
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 40, y, steps=4)
    page.mouse.up()
    turned = page.evaluate("window.bandlimit.getView()")
    assert turned["yaw_deg"] == pytest.approx(10.0 + 0.3 * 40)
    page.mouse.wheel(0, 100)
    page.wait_for_function("window.bandlimit.getView().height !== 16")
    zoomed = page.evaluate("window.bandlimit.getView()")
    assert zoomed["height"] == pytest.approx(16.0 * math.exp(0.2))

    frames = page.evaluate("window.bandlimit.frames")
    page.click("#play")
    page.wait_for_function(f"window.bandlimit.frames >= {frames + 4}")
    moving = page.evaluate("window.bandlimit.getView()")
    assert page.evaluate("window.bandlimit.playing")
    assert moving["origin"] != zoomed["origin"]
    page.click("#play")
    assert not page.evaluate("window.bandlimit.playing")
    times = page.evaluate("window.bandlimit.frameTimes()")
    assert set(times) == {"original", "ours", "supersampled"}
    assert all(t is not None and 0 < t < 10_000 for t in times.values())
    assert viewer.problems() == []


def test_source_of_ours_is_one_click_away(viewer: OpenPage) -> None:
    page = viewer.page
    source = page.locator("#source-ours pre")
    assert not source.is_visible()
    page.click("#source-ours summary")
    assert source.is_visible()
    assert "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)" in source.inner_text()


def test_tuned_file_is_what_the_ours_pane_draws(browser: BrowserContext, tmp_path: Path) -> None:
    """--tuned: a GLSL 330 compile output with only some sites replaced is drawn as it is."""
    program = load_shader(builtin_path("checker2"))
    partial = compile_program(program, CompileOptions(sites=(1, 3))).glsl
    full = compile_program(program, CompileOptions()).glsl
    tuned = tmp_path / "checker2_tuned.glsl"
    tuned.write_text(partial)
    page_path = write_viewer(builtin_path("checker2"), tmp_path / "tuned.html", tuned,
                             options=ViewerOptions(spp=4))
    opened = open_page(browser, page_path)
    opened.page.wait_for_function("window.bandlimit && window.bandlimit.ready")
    view = SCENE.validation[1]
    set_view(opened.page, view)
    web, ref = read_pane(opened.page, "ours"), moderngl_pane(partial, view)
    assert np.abs(web - ref).mean() <= 2.0
    assert np.abs(moderngl_pane(full, view) - ref).mean() > 5.0  # the file matters
    assert opened.page.locator("#spp").input_value() == "4"
    assert opened.problems() == []
    opened.page.close()


def test_textures_are_the_renderers(browser: BrowserContext, tmp_path: Path) -> None:
    """A sampler2D shader: the texture arrives the right way up, mipmapped and filtered as in
    the renderer (an upside-down upload would differ by a third of the range)."""
    image = np.zeros((16, 32, 4), dtype=np.uint8)
    image[..., 3] = 255
    image[:8, :, 0] = 255  # top half red, left half green, a blue bar: no symmetry
    image[:, :16, 1] = 200
    image[4:6, 20:30, 2] = 255
    shader = Path(__file__).parent / "corpus" / "valid" / "texture_shade.glsl"
    page_path = write_viewer(shader, tmp_path / "texture.html",
                             options=ViewerOptions(textures={"u_tex": image}))
    opened = open_page(browser, page_path)
    opened.page.wait_for_function("window.bandlimit && window.bandlimit.ready")
    view = SCENE.train[0]
    set_view(opened.page, view)
    original = emit_program(load_shader(shader), EmitOptions(target="es300", as_kind="shade"))
    web = read_pane(opened.page, "original")
    ref = to_8bit(Renderer(original, RES, textures={"u_tex": image}).render(view), bottom_up=False)
    flipped = to_8bit(Renderer(original, RES, textures={"u_tex": image[::-1]}).render(view), bottom_up=False)
    assert np.abs(web - ref.astype(int)).mean() <= 2.0
    assert np.abs(web - flipped.astype(int)).mean() > 20.0
    assert opened.problems() == []
    opened.page.close()
