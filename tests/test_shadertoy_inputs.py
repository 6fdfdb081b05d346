"""One table of Shadertoy's inputs (`bandlimit.shadertoy`) serves the front end and the renderer.

Before, the front end knew ten names and the renderer thirteen: a shader reading `iFrameRate`
rendered but did not compile. Now both read the same table: every input the front end accepts
implicitly is one the renderer declares and sets, with the same type.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import parse_shader
from bandlimit.front.glsl.unit import SHADERTOY_UNIFORMS
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import SCENE
from bandlimit.render.wrapper import implicit_declarations, shadertoy_uniforms
from bandlimit.shadertoy import INPUTS, still_frame
from bandlimit.sources import shade_source


def test_the_front_end_reads_every_input_it_can_represent() -> None:
    assert set(SHADERTOY_UNIFORMS) == {n for n, i in INPUTS.items() if not i.array}
    assert all(SHADERTOY_UNIFORMS[n].glsl == i.glsl_type for n, i in INPUTS.items() if not i.array)


@pytest.mark.parametrize("name", list(INPUTS))
def test_the_renderer_declares_each_input_a_text_uses(name: str) -> None:
    text = f"vec3 shade(vec2 p) {{ return vec3({name}); }}"
    assert implicit_declarations(text) == INPUTS[name].declaration(name) + "\n"
    assert implicit_declarations(f"uniform float {name};\n" + text) == ""  # declared: left alone


def test_still_frame_values_are_the_renderers() -> None:
    values = shadertoy_uniforms(64, 32)
    assert values == still_frame(64, 32) and values["iResolution"] == (64.0, 32.0, 1.0)
    assert set(values) == {n for n, i in INPUTS.items() if i.still is not None}


def test_a_mainimage_reading_iframerate_compiles_and_renders(tmp_path: Path) -> None:
    path = tmp_path / "rate.glsl"
    path.write_text("void mainImage(out vec4 c, in vec2 fc) {\n"
                    "    c = vec4(vec3(iFrameRate / 120.0, iSampleRate / 88200.0, 0.0), 1.0);\n}\n")
    program = parse_shader(path.read_text(), str(path))
    assert [(u.name, u.declared) for u in program.uniforms] == [("iFrameRate", False), ("iSampleRate", False)]
    image = Renderer(shade_source(path), 8).render(SCENE.train[0])
    assert np.allclose(image, (0.5, 0.5, 0.0), atol=1e-6)  # 60 fps, 44.1 kHz in a still frame


def test_an_input_array_is_an_unknown_identifier_not_a_crash() -> None:
    with pytest.raises(BandlimitError, match="iChannelResolution"):
        parse_shader("void mainImage(out vec4 c, in vec2 fc) { c = vec4(iChannelResolution[0], 1.0); }")
