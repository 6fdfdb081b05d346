"""Draw a full-screen fragment shader into a float32 framebuffer and read it back.

The vertex stage is fixed (a full-screen triangle pair); callers write only the fragment
shader. Readback is RGBA float32, shape (height, width, 4), row 0 at the *bottom* of the image
(OpenGL's convention; `render.images` flips for PNGs).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import cast

import moderngl
import numpy as np

from bandlimit.render.context import gl_context

VERTEX_SHADER = """#version 330
in vec2 in_pos;
void main() { gl_Position = vec4(in_pos, 0.0, 1.0); }
"""

_QUAD = np.array([-1, -1, 1, -1, -1, 1, -1, 1, 1, -1, 1, 1], dtype="f4")

UniformValue = float | int | tuple[float, ...] | np.ndarray


class ShaderCompileError(RuntimeError):
    """The driver rejected a generated shader (a bug in bandlimit, not in the user's input)."""


@dataclass
class QuadProgram:
    """A compiled full-screen program with its own vertex array; reuse it across draws."""

    program: moderngl.Program
    vao: moderngl.VertexArray

    def set_uniforms(self, uniforms: Mapping[str, UniformValue]) -> None:
        for name, value in uniforms.items():
            if name in self.program:
                # the stubs' union of member kinds: a name given a value is a plain uniform
                member = cast(moderngl.Uniform, self.program[name])
                if isinstance(value, np.ndarray):
                    dtype = "f4" if value.dtype.kind == "f" else value.dtype
                    member.write(value.astype(dtype).tobytes())
                else:
                    member.value = value


def compile_quad(fragment_source: str, ctx: moderngl.Context | None = None) -> QuadProgram:
    """Compile `fragment_source` (a complete `#version 330` fragment shader) for full-screen
    draws."""
    ctx = ctx or gl_context()
    try:
        program = ctx.program(vertex_shader=VERTEX_SHADER, fragment_shader=fragment_source)
    except moderngl.Error as exc:
        raise ShaderCompileError(f"{exc}\n--- fragment shader ---\n{fragment_source}") from exc
    vbo = ctx.buffer(_QUAD.tobytes())
    vao = ctx.vertex_array(program, [(vbo, "2f", "in_pos")])
    return QuadProgram(program, vao)


@dataclass
class FloatTarget:
    """An RGBA32F framebuffer of a fixed size."""

    fbo: moderngl.Framebuffer
    width: int
    height: int

    def read(self) -> np.ndarray:
        data = self.fbo.read(components=4, dtype="f4")
        return np.frombuffer(data, dtype=np.float32).reshape(self.height, self.width, 4).copy()


def float_target(width: int, height: int, ctx: moderngl.Context | None = None) -> FloatTarget:
    ctx = ctx or gl_context()
    tex = ctx.texture((width, height), 4, dtype="f4")
    return FloatTarget(ctx.framebuffer(color_attachments=[tex]), width, height)


def draw(quad: QuadProgram, target: FloatTarget, uniforms: Mapping[str, UniformValue] | None = None,
         blend_add: bool = False) -> None:
    """One full-screen draw into `target`; `blend_add` accumulates onto what is there."""
    ctx = quad.program.ctx
    target.fbo.use()
    ctx.viewport = (0, 0, target.width, target.height)
    quad.set_uniforms(uniforms or {})
    if blend_add:
        ctx.enable(moderngl.BLEND)
        ctx.blend_func = moderngl.ONE, moderngl.ONE
        ctx.blend_equation = moderngl.FUNC_ADD, moderngl.FUNC_ADD  # colour and alpha
    else:
        ctx.disable(moderngl.BLEND)
    quad.vao.render(moderngl.TRIANGLES)
    if blend_add:
        ctx.disable(moderngl.BLEND)


def render_fragment(fragment_source: str, width: int, height: int,
                    uniforms: Mapping[str, UniformValue] | None = None) -> np.ndarray:
    """Compile, draw once and read back: (height, width, 4) float32, row 0 at the bottom."""
    quad = compile_quad(fragment_source)
    target = float_target(width, height)
    target.fbo.clear(0.0, 0.0, 0.0, 0.0)
    draw(quad, target, uniforms)
    return target.read()
