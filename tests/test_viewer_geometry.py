"""`bandlimit view --geometry`: the page's panes draw what the renderer draws on an object.

The browser helpers are `test_viewer_page`'s (system Chromium, SwiftShader WebGL2).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import asdict

import numpy as np
import pytest
from playwright.sync_api import BrowserContext

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.sampling import Sampling
from bandlimit.render.scene import scene_for
from bandlimit.report.viewer import ViewerOptions, write_viewer
from bandlimit.shaders import builtin_path
from test_viewer_page import (
    RES,
    OpenPage,
    chromium,
    moderngl_pane,
    open_page,
    read_pane,
    set_view,
)

pytestmark = pytest.mark.slow
SPHERE = scene_for("sphere")


@pytest.fixture(scope="module")
def sphere_page(tmp_path_factory: pytest.TempPathFactory
                ) -> Iterator[tuple[OpenPage, BrowserContext]]:
    path = write_viewer(builtin_path("checker2"), tmp_path_factory.mktemp("view") / "sphere.html",
                        options=ViewerOptions(geometry="sphere"))
    with chromium() as context:
        opened = open_page(context, path)
        opened.page.wait_for_function("window.bandlimit && window.bandlimit.ready && "
                                      "window.bandlimit.frames >= 3")
        yield opened, context
        opened.page.close()


def test_sphere_page_has_the_orbit_views_and_cameras(
        sphere_page: tuple[OpenPage, BrowserContext]) -> None:
    viewer, _ = sphere_page
    views = viewer.page.evaluate("window.bandlimit.scene.views")
    assert [v["geometry"] for v in views] == ["sphere"] * 10
    for view in SPHERE.views("all")[::4]:
        js = viewer.page.evaluate("([v, w, h]) => window.bandlimit.camera(v, w, h)",
                                  [asdict(view), RES, RES])
        cam = view.camera(RES, RES)
        for name in ("eye", "dir0", "dirdx", "dirdy"):
            np.testing.assert_allclose(np.array(js[name]), np.array(getattr(cam, name)),
                                       rtol=1e-12, atol=1e-15)
    assert viewer.problems() == []


def test_sphere_panes_match_moderngl(sphere_page: tuple[OpenPage, BrowserContext]) -> None:
    viewer, _ = sphere_page
    program = load_shader(builtin_path("checker2"))
    ours = compile_program(program, CompileOptions(target="es300", as_shade=True)).glsl
    original = emit_program(program, EmitOptions(target="es300", as_kind="shade"))
    view = SPHERE.train[1]
    set_view(viewer.page, view)
    web, ref = read_pane(viewer.page, "ours"), moderngl_pane(ours, view)
    assert (ref == 0).all(axis=-1).mean() > 0.3  # the background is black
    assert np.abs(web - ref).mean() <= 2.0
    viewer.page.evaluate("window.bandlimit.setSpp(16)")
    web = read_pane(viewer.page, "supersampled")
    assert np.abs(web - moderngl_pane(original, view, Sampling("gaussian", 16, 0))).mean() <= 2.0
    assert viewer.problems() == []
