"""Check emitted GLSL with glslangValidator, whatever its entry-point form.

`shade` and `mainImage` texts are library code with no `main()`; `standalone` completes them
into a fragment shader of the chosen dialect (declaring Shadertoy's implicit uniforms, which
the text leaves to its host) so that every emitted form can be validated as a whole shader; a
three.js-form `main` (`program.host_form`) gets what three.js puts before it.
"""

from __future__ import annotations

from bandlimit.back.glsl.emit import declaration
from bandlimit.back.glsl.program import EmitOptions, direct_inputs, host_form, version_header
from bandlimit.glslang import GlslangMessage, errors
from bandlimit.inputs import THREE_FRAGMENT_PRELUDE
from bandlimit.ir.program import Program
from bandlimit.ir.types import Type

_OUT = "bl_validate_out"  # `bl_` is reserved, so no emitted name can clash


def standalone(text: str, program: Program, options: EmitOptions = EmitOptions(),
               coord: str = "gl_FragCoord.xy") -> str:
    """`text` (emitted from `program` with `options`) as a complete fragment shader whose
    entry point gets the GLSL expression `coord` (a vec2) as its spatial input; a `main`
    text is complete already and is returned unchanged."""
    kind = options.as_kind or program.entry.kind
    if kind == "main" and host_form(program):  # as three.js compiles a ShaderMaterial
        return THREE_FRAGMENT_PRELUDE + "#line 1\n" + text
    if kind == "main":
        return text
    head, text = _split_header(text)
    if not head:
        samplers = any(u.type.scalar == "sampler2D" for u in program.uniforms)
        head = version_header(options.target, samplers)
    declared_all = options.as_kind == "shade"
    implicit = "".join(f"uniform {declaration(u.type, u.name)};\n" for u in program.uniforms
                       if not u.declared and not declared_all)
    if kind == "mainImage":
        call = f"mainImage({_OUT}, {coord});"
    else:
        name = program.entry.name if options.as_kind is None else "shade"
        direct = direct_inputs(program)
        value = f"{name}({', '.join(_sample(n.type, coord) for n in direct) or coord})"
        ty = program.result.type.glsl if options.as_kind is None else _shade_type(program)
        color = {"float": f"vec4(vec3({value}), 1.0)", "vec3": f"vec4({value}, 1.0)"}.get(ty, value)
        call = f"{_OUT} = {color};"
    return f"{head}{implicit}{text}\nout vec4 {_OUT};\nvoid main() {{ {call} }}\n"


def _sample(t: Type, coord: str) -> str:
    """A value of type `t` made from the vec2 `coord`, for a direct input."""
    if t.scalar != "float":
        return f"{t.glsl}({coord}.x)"
    return {1: f"{coord}.x", 2: coord, 3: f"vec3({coord}, 0.0)", 4: f"vec4({coord}, 0.0, 1.0)"}[t.n]


def _split_header(text: str) -> tuple[str, str]:
    """The leading `#version` and `precision` lines, and the rest."""
    lines = text.splitlines(keepends=True)
    n = 0
    while n < len(lines) and lines[n].startswith(("#version", "precision")):
        n += 1
    return "".join(lines[:n]), "".join(lines[n:])


def _shade_type(program: Program) -> str:
    return program.result.type.glsl if program.entry.kind == "shade" else "vec4"


def emitted_errors(text: str, program: Program,
                   options: EmitOptions = EmitOptions()) -> list[GlslangMessage]:
    """glslangValidator's errors for emitted `text` (empty when it is valid GLSL)."""
    return errors(standalone(text, program, options))
