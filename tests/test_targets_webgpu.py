"""The translated outputs draw the same picture: checker2's and circles1's WGSL and SPIR-V,
rendered through wgpu (WebGPU on Vulkan), against the GLSL output drawn by our OpenGL context.

wgpu is not a dependency: this runs where `wgpu` (PyPI, tested 0.32.0) imports and finds a
Vulkan adapter (on Debian, Mesa's lavapipe: `mesa-vulkan-drivers`), and skips otherwise.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from bandlimit.back.targets import missing_tools, translations
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.context import gl_context
from bandlimit.shaders import builtin_path

wgpu = pytest.importorskip("wgpu", reason="wgpu (PyPI) is not installed")
N, SCALE = 96, 3.0  # p spans [0, SCALE]² over N × N pixels
CORNERS = "vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0)"  # one full-screen triangle

VERTEX_WGSL = f"""
struct Out {{ @builtin(position) pos: vec4<f32>, @location(0) p: vec2<f32> }};
@vertex fn vs(@builtin(vertex_index) i: u32) -> Out {{
    var corners = array<vec2<f32>, 3>({CORNERS});
    let v = corners[i];
    return Out(vec4(v, 0.0, 1.0), (v * 0.5 + 0.5) * {SCALE});
}}
"""
VERTEX_GLSL = f"""#version 330
out vec2 bl_p;
void main() {{
    vec2 v = vec2[3]({CORNERS})[gl_VertexID];
    bl_p = (v * 0.5 + 0.5) * {SCALE};
    gl_Position = vec4(v, 0.0, 1.0);
}}
"""


@pytest.fixture(scope="module")
def device() -> Any:
    if missing_tools("wgsl"):
        pytest.skip(f"not installed: {', '.join(missing_tools('wgsl'))}")
    adapter = wgpu.gpu.request_adapter_sync(power_preference="high-performance")
    if adapter is None:
        pytest.skip("wgpu finds no adapter (on Debian: mesa-vulkan-drivers)")
    return adapter.request_device_sync()


def render_wgpu(device: Any, fragment: str | bytes) -> np.ndarray:
    """The fragment module (WGSL text or SPIR-V bytes; entry `main`) over the triangle."""
    pipeline = device.create_render_pipeline(
        layout="auto",
        vertex={"module": device.create_shader_module(code=VERTEX_WGSL), "entry_point": "vs"},
        fragment={"module": device.create_shader_module(code=fragment), "entry_point": "main",
                  "targets": [{"format": "rgba32float"}]},
        primitive={"topology": "triangle-list"})
    usage = wgpu.TextureUsage.RENDER_ATTACHMENT | wgpu.TextureUsage.COPY_SRC
    texture = device.create_texture(size=(N, N, 1), format="rgba32float", usage=usage)
    encoder = device.create_command_encoder()
    render = encoder.begin_render_pass(color_attachments=[{
        "view": texture.create_view(), "load_op": "clear", "store_op": "store",
        "clear_value": (0, 0, 0, 0)}])
    render.set_pipeline(pipeline)
    render.draw(3)
    render.end()
    device.queue.submit([encoder.finish()])
    data = device.queue.read_texture({"texture": texture}, {"bytes_per_row": N * 16}, (N, N, 1))
    return np.frombuffer(data, dtype=np.float32).reshape(N, N, 4)[::-1]  # bottom row first


def render_gl(glsl: str) -> np.ndarray:
    ctx = gl_context()
    fragment = ("#version 330\n" + glsl + "\nin vec2 bl_p;\nout vec4 bl_out;\n"
                "void main() { bl_out = vec4(shade_bl(bl_p), 1.0); }\n")
    program = ctx.program(vertex_shader=VERTEX_GLSL, fragment_shader=fragment)
    fbo = ctx.framebuffer([ctx.renderbuffer((N, N), 4, dtype="f4")])
    fbo.use()
    ctx.viewport = (0, 0, N, N)
    ctx.vertex_array(program, []).render(vertices=3)
    image = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype=np.float32).reshape(N, N, 4)
    for resource in (fbo, program):
        resource.release()
    return image


@pytest.mark.parametrize("name", ["checker2", "circles1"])
def test_wgsl_and_spirv_render_as_the_glsl(device: Any, name: str) -> None:
    path = builtin_path(name)
    assert path is not None
    glsl = compile_program(load_shader(path), CompileOptions(as_shade=True)).glsl
    out = translations(glsl, ["spirv", "wgsl"])
    reference = render_gl(glsl)
    assert len(np.unique(np.round(reference[..., 0], 3))) > 10  # grey levels, not flat
    for target in ("wgsl", "spirv"):
        image = render_wgpu(device, out[target].data)
        assert np.abs(image - reference).max() < 1e-4, (name, target)
