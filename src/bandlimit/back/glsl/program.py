"""A whole `Program` as GLSL text, in the entry-point form of the input or another one.

- `shade`: uniforms, the caller's preamble, `RET NAME(vec2 PARAM) {...}`; library code, so no
  `#version` line unless the input had one.
- `mainImage`: a Shadertoy drop-in; Shadertoy's implicit uniforms stay undeclared.
- `main`: a complete fragment shader (`#version`, precision, an `out vec4`), reading
  `gl_FragCoord`. Core 3.30 and ES 3.00 have no `gl_FragColor`, so writing it becomes a
  declared output.

`EmitOptions.as_kind="shade"` turns any program into `RET shade(vec2 p)` with every uniform
declared: the renderer draws any input on its own scene through that one form.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Literal

from bandlimit.back.glsl.emit import declaration, emit_function
from bandlimit.back.glsl.namer import Namer
from bandlimit.ir.build import construct, fconst
from bandlimit.ir.node import Node
from bandlimit.ir.program import EntryKind, Program
from bandlimit.ir.types import FLOAT, VEC2, VEC3, VEC4

Target = Literal["glsl330", "es300"]

CALLED = re.compile(r"\b([A-Za-z_]\w*)\s*\(")

VERSION_LINE: dict[str, str] = {"glsl330": "#version 330", "es300": "#version 300 es"}


@dataclass(frozen=True)
class EmitOptions:
    target: Target = "glsl330"
    as_kind: EntryKind | None = None  # None: the input's own entry kind


def version_header(target: Target, samplers: bool = False) -> str:
    """The `#version` line, plus the default precisions ES needs (highp: the IR is float32
    and int32 throughout, and ES fragment shaders default int to mediump)."""
    lines = [VERSION_LINE[target]]
    if target == "es300":
        lines += ["precision highp float;", "precision highp int;"]
        if samplers:
            lines.append("precision highp sampler2D;")
    return "\n".join(lines) + "\n"


def as_vec4(value: Node) -> Node:
    """A colour written to a `vec4` output: floats are grey, vec3s opaque."""
    if value.type == FLOAT:
        value = construct(VEC3, [value])
    if value.type == VEC3:
        return construct(VEC4, [value, fconst(1.0)])
    if value.type != VEC4:
        raise ValueError(f"cannot write a {value.type} as a colour")
    return value


def spatial_input(program: Program, coord: str, namer: Namer) -> tuple[str, list[str]]:
    """The text that reads the program's spatial input from the target's coordinate, and
    the statements that must precede it."""
    have = VEC4 if coord == "gl_FragCoord" else VEC2
    if program.input.type == have:
        return coord, []
    if program.input.type == VEC4:  # a vec2 standing in for gl_FragCoord (pixel centre, z)
        local = namer.fresh("fragCoord")
        return local, [f"vec4 {local} = vec4({coord}, 0.5, 1.0);"]
    if program.input.type == VEC2:
        return f"{coord}.xy", []
    raise ValueError(f"spatial input of type {program.input.type}")


def global_namer(program: Program, preamble: str = "", extra: Iterable[str] = ()) -> Namer:
    """A namer holding the globals a function body sees: uniforms, `extra` names, and every
    name called in `preamble` (a local named like a preamble function would hide it;
    over-reserving only renames)."""
    namer = Namer([u.name for u in program.uniforms] + list(extra))
    for called in CALLED.findall(preamble):
        namer.reserve(called)
    return namer


def head_sections(program: Program, options: EmitOptions,
                  extra_uniforms: Iterable[str] = ()) -> list[str]:
    """The `#version` header (complete `main` shaders, or inputs that had one) and the uniform
    declarations; `extra_uniforms` are further `uniform` declarations (without the keyword)."""
    kind = options.as_kind or program.entry.kind
    # The renderer sets every uniform of the `shade` form; a `main` shader is complete.
    declare_all = options.as_kind == "shade" or kind == "main"
    sections: list[str] = []
    if kind == "main" or (options.as_kind is None and program.version is not None):
        samplers = any(u.type.scalar == "sampler2D" for u in program.uniforms)
        sections.append(version_header(options.target, samplers))
    decls = [f"uniform {declaration(u.type, u.name)};" for u in program.uniforms
             if u.declared or declare_all]
    decls += [f"uniform {decl};" for decl in extra_uniforms]
    if decls:
        sections.append("\n".join(decls) + "\n")
    return sections


def output_name(program: Program, namer: Namer) -> str:
    """The `out vec4` of a complete `main` shader: the input's own name, or `fragColor`
    (core 3.30 and ES 3.00 have no `gl_FragColor`)."""
    out = program.entry.out_name if program.entry.kind == "main" else None
    return namer.fresh(out if out and out != "gl_FragColor" else "fragColor")


def emit_program(program: Program, options: EmitOptions = EmitOptions(), *, preamble: str = "",
                 notes: Mapping[Node, str] | None = None) -> str:
    """Complete, deterministic GLSL text for `program` (see the module docstring)."""
    source = program.entry.kind
    kind = options.as_kind or source
    namer = global_namer(program, preamble)
    sections = head_sections(program, options)

    result = program.result
    assign_to: str | None = None
    if kind == "shade":
        name = namer.reserve(program.entry.name if options.as_kind is None else "shade")
        param = namer.fresh(program.entry.param if source == "shade" else "p")
        spatial, prologue = spatial_input(program, param, namer)
        signature = f"{result.type.glsl} {name}(vec2 {param})"
    elif kind == "mainImage":
        namer.reserve("mainImage")
        same = source == "mainImage"
        coord = namer.fresh(program.entry.param if same else "fragCoord")
        assign_to = namer.fresh((program.entry.out_name or "fragColor") if same else "fragColor")
        spatial, prologue = spatial_input(program, coord, namer)
        signature = f"void mainImage(out vec4 {assign_to}, in vec2 {coord})"
        result = as_vec4(result)
    else:
        assign_to = output_name(program, namer)
        sections.append(f"out vec4 {assign_to};\n")
        spatial, prologue = spatial_input(program, "gl_FragCoord", namer)
        signature = "void main()"
        result = as_vec4(result)

    if preamble.strip():
        sections.append(preamble.rstrip("\n") + "\n")
    function = emit_function(signature, {program.input: spatial}, result, program.names, notes,
                             namer, assign_to=assign_to, prologue=prologue)
    sections.append(function)
    return "\n".join(sections)
