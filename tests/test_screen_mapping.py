"""Screen-space shaders on the plane: one screen (SCREEN_RESOLUTION² pixels) is one unit of p.

A `main()` shader reading `gl_FragCoord.xy / u_resolution` (or a `mainImage` reading
`fragCoord / iResolution.xy`) sees st = p, so its pattern has the scale it has on screen,
once per plane unit; the compiled output sees the same coordinate and footprint.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.groundtruth import cache_key
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import View
from bandlimit.sources import SCREEN_RESOLUTION, screen_space, shade_source

SIZE = 48
# Looking almost straight down from a height of 1: about 0.7 units of p across the image.
TOP = View(yaw_deg=90.0, height=2.0, pitch_deg=89.0)

MAIN_STRIPES = """uniform vec2 u_resolution;
void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    gl_FragColor = vec4(vec3(step(0.5, fract(st.x))), 1.0);
}
"""

MAIN_IMAGE_STRIPES = """void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    fragColor = vec4(vec3(step(0.5, fract(uv.x))), 1.0);
}
"""


def _write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _plane_x(view: View) -> np.ndarray:
    """p.x at every pixel centre, (SIZE, SIZE), row 0 at the bottom like the renders."""
    s = np.arange(SIZE) + 0.5
    sx, sy = np.meshgrid(s, s)
    return view.plane_points(sx, sy, SIZE, SIZE)[..., 0]


def _expected_stripes(view: View, margin: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    """step(0.5, fract(p.x)) and a mask of pixels `margin` from its edges (a pixel spans
    about 0.03 units of p in these views, so centres 0.05 from an edge are unambiguous)."""
    f = _plane_x(view) % 1.0
    clear = np.minimum(np.abs(f - 0.5), np.minimum(f, 1.0 - f)) > margin
    return (f >= 0.5).astype(np.float32), clear


@pytest.mark.parametrize("name, text", [("stripes.frag", MAIN_STRIPES),
                                         ("stripes_st.glsl", MAIN_IMAGE_STRIPES)])
def test_screen_shader_has_period_one_in_p(tmp_path: Path, name: str, text: str) -> None:
    view = View(yaw_deg=90.0, height=4.0, pitch_deg=89.0)  # about 1.4 units across: both halves
    image = Renderer(shade_source(_write(tmp_path, name, text)), SIZE).render(view, Sampling())
    expected, clear = _expected_stripes(view)
    assert clear.sum() > SIZE * SIZE // 2
    assert np.array_equal(image[..., 0][clear], expected[clear])
    assert 0.2 < expected[clear].mean() < 0.8  # both stripes are in the picture


def test_compiled_output_sees_the_same_coordinate_and_footprint(tmp_path: Path) -> None:
    path = _write(tmp_path, "stripes.frag", MAIN_STRIPES)
    compiled = compile_program(load_shader(path), CompileOptions(as_shade=True)).glsl
    view = View(yaw_deg=90.0, height=4.0, pitch_deg=89.0)
    image = Renderer(compiled, SIZE).render(view, Sampling())[..., 0]
    expected, clear = _expected_stripes(view, margin=0.12)  # 4 pixels: beyond the filter
    # magnified (≈ 30 pixels per period): away from edges the band-limited step is the step
    assert np.abs(image[clear] - expected[clear]).max() < 0.1
    # far away the stripes are minified below a pixel: with the footprint scaled like p the
    # band-limited output is their mean, a flat grey, where the aliased original is not
    far = View(yaw_deg=90.0, height=400.0, pitch_deg=89.0)
    grey = Renderer(compiled, SIZE).render(far, Sampling())[..., 0]
    aliased = Renderer(shade_source(path), SIZE).render(far, Sampling())[..., 0]
    assert abs(float(grey.mean()) - 0.5) < 0.05 and float(grey.std()) < 0.05
    assert float(aliased.std()) > 0.3


def test_which_shaders_are_screen_space() -> None:
    assert screen_space(MAIN_STRIPES) and screen_space(MAIN_IMAGE_STRIPES)
    assert not screen_space("vec3 shade(vec2 p) { return vec3(step(0.5, fract(p.x))); }")
    assert not screen_space("// not iResolution\nvec3 shade(vec2 p) { return vec3(p.x); }")


def test_shade_form_is_not_scaled() -> None:
    text = "vec3 shade(vec2 p) { return vec3(step(0.5, fract(p.x))); }\n"
    view = View(yaw_deg=90.0, height=4.0, pitch_deg=89.0)
    image = Renderer(text, SIZE).render(view, Sampling())
    expected, clear = _expected_stripes(view)
    assert np.array_equal(image[..., 0][clear], expected[clear])


def test_resolution_uniform_is_the_fixed_screen(tmp_path: Path) -> None:
    text = ("uniform vec2 u_resolution;\n"
            "void main() { gl_FragColor = vec4(u_resolution / 1024.0, 0.0, 1.0); }\n")
    image = Renderer(shade_source(_write(tmp_path, "res.frag", text)), SIZE).render(TOP, Sampling())
    assert np.allclose(image[..., :2], SCREEN_RESOLUTION / 1024.0)


def test_cache_key_names_the_mapping() -> None:
    sampling = Sampling("gaussian", 4, 1)
    screen = cache_key(MAIN_STRIPES, TOP, sampling, (SIZE, SIZE)).text
    plane = cache_key("vec3 shade(vec2 p) { return vec3(p.x); }", TOP, sampling, (SIZE, SIZE)).text
    assert '"screen"' in screen and '"screen"' not in plane
