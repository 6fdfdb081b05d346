"""A real client: the built-in materials as three.js ShaderMaterials in headless Chromium.

The acceptance of issue 16, item 5: on a UV sphere and a torus knot, for checker, circles and
brick, the band-limited material's L2 against the jittered ground truth is below 16 spp's,
and the page logs no console error and requests nothing outside itself. The ground truth
here has 128 frames (the script's default is 512; docs/threejs.md has the table).
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from bandlimit.glslang import errors
from bandlimit.inputs import THREE_FRAGMENT_PRELUDE
from bandlimit.report.browser import OpenPage
from bandlimit.report.threejs import (
    GEOMETRIES,
    MATERIALS,
    THREE_DIR,
    CheckResult,
    MissingThreeJs,
    ThreeOptions,
    check_page,
    bandlimited_material,
    material_shader,
    measure,
    measured_pixels,
    page_config,
    write_page,
)
from bandlimit.shaders import builtin_path

INSTALLED = (THREE_DIR / "node_modules" / "three" / "build" / "three.module.js").is_file()
needs_three = pytest.mark.skipif(
    not INSTALLED, reason="three.js is not installed: scripts/setup.sh runs npm ci in "
                          "clients/threejs (CI does)")
OPTIONS = ThreeOptions(gt_frames=128)


@pytest.fixture(scope="module")
def opened(tmp_path_factory: pytest.TempPathFactory) -> Iterator[OpenPage]:
    with check_page(OPTIONS, tmp_path_factory.mktemp("threejs")) as page:
        yield page


@pytest.fixture(scope="module")
def result(opened: OpenPage) -> CheckResult:
    return measure(opened, OPTIONS)


def test_the_pinned_version_is_installed() -> None:
    pinned = json.loads((THREE_DIR / "package.json").read_text())["dependencies"]["three"]
    assert re.fullmatch(r"\d+\.\d+\.\d+", pinned)  # exact: no range
    lock = json.loads((THREE_DIR / "package-lock.json").read_text())
    assert lock["packages"]["node_modules/three"]["version"] == pinned
    if INSTALLED:
        installed = json.loads((THREE_DIR / "node_modules" / "three" / "package.json").read_text())
        assert installed["version"] == pinned


def test_page_shaders_are_the_compilers_drop_ins_and_validate() -> None:
    config = page_config(ThreeOptions(materials=("checker2",)))
    original = config["materials"]["checker2/original"]["fragment"]
    assert original == material_shader("checker2") and "varying vec2 vUv;" in original
    ours = bandlimited_material(original, "checker2")
    fragment = config["materials"]["checker2/bandlimited"]["fragment"]
    assert fragment == ours.glsl  # the compiler's output as it is: no adapter around it
    assert "gl_FragColor = shade_bl(vUv, dFdx(vUv), dFdy(vUv));" in fragment
    assert all(site.chosen for site in ours.sites)  # every site replaced
    assert "varying vec2 vUv;" in config["vertexShader"]
    for material in config["materials"].values():
        # three.js's ShaderMaterial prefix: `#version 300 es`, `varying` as `in`, precision
        assert errors(THREE_FRAGMENT_PRELUDE + material["fragment"]) == []


def test_measured_pixels_mask_uv_jumps_not_seams() -> None:
    n = 40
    uv = np.zeros((n, n, 4), dtype=np.float32)
    uv[..., 0] = np.linspace(0.2, 0.4, n)[None, :]
    uv[:, 30:, 0] += 0.5  # another part of the surface from column 30
    uv[..., 1] = np.linspace(0.95, 1.05, n)[:, None] % 1.0  # the v seam: no jump
    coverage = np.ones((n, n), dtype=np.float32)
    coverage[:, :3] = 0.5  # a silhouette: partly covered
    mask = measured_pixels(coverage, uv, radius=4)
    assert not mask[:, :3].any() and mask[:, 3:25].all()
    assert not mask[:, 26:34].any() and mask[:, 35:].all()


@needs_three
def test_camera_matches_threes_unprojection(opened: OpenPage) -> None:
    """How our renderer would see the same camera (`Pinhole.camera`, render.scene.Camera)."""
    res = OPTIONS.resolution
    points = [[0.5, 0.5], [res - 0.5, 0.5], [res / 2, res / 2], [17.5, 200.5]]
    for name, geometry in GEOMETRIES.items():
        theirs = opened.page.evaluate("([g, p]) => window.blThree.rays(g, p)", [name, points])
        cam = geometry.camera.camera(res, res)
        for (x, y), ray in zip(points, theirs, strict=True):
            d = np.array(cam.dir0) + x * np.array(cam.dirdx) + y * np.array(cam.dirdy)
            np.testing.assert_allclose(d / np.linalg.norm(d), ray, atol=1e-6)


@needs_three
@pytest.mark.slow  # 6 × (128 + 18) software-WebGL frames: about a minute
def test_bandlimited_beats_16spp_without_console_errors(result: CheckResult) -> None:
    assert result.problems == ()
    assert result.revision == json.loads((THREE_DIR / "package.json").read_text())[
        "dependencies"]["three"].split(".")[1]
    assert "SwiftShader" in result.renderer
    assert {(c.geometry, c.material) for c in result.cases} == {
        (g, m) for g in GEOMETRIES for m in MATERIALS}
    for case in result.cases:
        l2 = case.l2
        assert case.pixels > 10_000, case  # of 65536: the mask leaves most of the surface
        assert all(math.isfinite(v) for v in l2.values())
        assert l2["16spp"] < l2["1spp"], case  # the page really aliases at 1 spp
        assert l2["bandlimited"] < l2["16spp"], case  # the acceptance
        # the truth resolves the difference: its noise is below the gap
        assert case.noise_floor < l2["16spp"] - l2["bandlimited"], case
    assert result.passed


def test_missing_three_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(MissingThreeJs, match="scripts/setup.sh"):
        write_page(tmp_path / "page.html", ThreeOptions(three_dir=tmp_path))
