"""A whole `Program` as GLSL text, in the entry-point form of the input or another one.

- `shade`: uniforms, the caller's preamble, `RET NAME(vec2 PARAM) {...}`; library code, so no
  `#version` line unless the input had one.
- `mainImage`: a Shadertoy drop-in; Shadertoy's implicit uniforms stay undeclared.
- `main`: a complete fragment shader (`#version`, precision, an `out vec4`), reading
  `gl_FragCoord`. Core 3.30 and ES 3.00 have no `gl_FragColor`, so writing it becomes a
  declared output.

`EmitOptions.as_kind="shade"` turns any program into `RET shade(vec2 p)` with every uniform
declared: the renderer draws any input on its own scene through that one form.

A program over *direct inputs* — `shade(vec3 p)`, or a `main()` reading `in`/`varying`
values — takes them as they are: the shade form is `RET shade(T INPUT, T2 HELD...)` (the
spatial input, then the held inputs, by their own names; the renderer binds them by role,
`bandlimit.inputs`), and the `main` form re-declares the inputs. A `main()` without `#version`
that writes `gl_FragColor` (ES 1.00, as three.js `ShaderMaterial` writes it) keeps that form:
`varying` declarations, `gl_FragColor`, no `#version`, three.js's injected uniforms left to it.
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


def direct_inputs(program: Program) -> tuple[Node, ...]:
    """The inputs a direct-input program (module docstring) takes by name, spatial first;
    empty for a coordinate program (`p`, `fragCoord`, `gl_FragCoord`)."""
    if program.entry.varyings:
        return (program.input, *program.held)
    return ()


def host_form(program: Program) -> bool:
    """Whether a `main` output keeps the three.js / ES 1.00 interface (module docstring)."""
    e = program.entry
    return (e.kind == "main" and bool(e.varyings) and program.version is None
            and e.out_name == "gl_FragColor")


def input_declarations(program: Program) -> str:
    """The `in`/`varying` declarations of a `main` output, in the input's order."""
    keep = host_form(program)
    lines = []
    for v in program.entry.varyings:
        keyword = "varying" if keep else "in"
        qualifier = f"{v.interpolation} " if v.interpolation and not keep else ""
        lines.append(f"{qualifier}{keyword} {declaration(v.type, v.name)};")
    return "\n".join(lines) + "\n" if lines else ""


def input_parameters(inputs: Iterable[Node], namer: Namer) -> tuple[list[str], dict[Node, str]]:
    """Parameters `T NAME` for inputs taken by name (fresh names in `namer`) and the text that
    reads each."""
    params, reads = [], {}
    for node in inputs:
        name = namer.fresh(node.attr)
        params.append(f"{node.type.glsl} {name}")
        reads[node] = name
    return params, reads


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
    declare_all = options.as_kind == "shade" or (kind == "main" and not host_form(program))
    sections: list[str] = []
    if kind == "main" and host_form(program):
        pass  # three.js supplies `#version` and precision
    elif kind == "main" or (options.as_kind is None and program.version is not None):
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
    if out == "gl_FragColor" and host_form(program):
        return out
    return namer.fresh(out if out and out != "gl_FragColor" else "fragColor")


def output_section(program: Program, name: str) -> list[str]:
    """A `main` output's declarations: its inputs, then its `out vec4` (none for gl_FragColor)."""
    decls = input_declarations(program) + ("" if name == "gl_FragColor" else f"out vec4 {name};\n")
    return [decls]


def emit_program(program: Program, options: EmitOptions = EmitOptions(), *, preamble: str = "",
                 notes: Mapping[Node, str] | None = None) -> str:
    """Complete, deterministic GLSL text for `program` (see the module docstring)."""
    source = program.entry.kind
    kind = options.as_kind or source
    direct = direct_inputs(program)
    namer = global_namer(program, preamble,
                         [v.name for v in program.entry.varyings] if kind == "main" else ())
    sections = head_sections(program, options)

    result = program.result
    assign_to: str | None = None
    reads: dict[Node, str] = {}
    prologue: list[str] = []
    if kind == "shade" and direct:
        name = namer.reserve(program.entry.name if options.as_kind is None else "shade")
        params, reads = input_parameters(direct, namer)
        signature = f"{result.type.glsl} {name}({', '.join(params)})"
    elif kind == "shade":
        name = namer.reserve(program.entry.name if options.as_kind is None else "shade")
        param = namer.fresh(program.entry.param if source == "shade" else "p")
        spatial, prologue = spatial_input(program, param, namer)
        reads = {program.input: spatial}
        signature = f"{result.type.glsl} {name}(vec2 {param})"
    elif kind == "mainImage" and direct:
        raise ValueError("a program over in/varying inputs has no mainImage form")
    elif kind == "mainImage":
        namer.reserve("mainImage")
        same = source == "mainImage"
        coord = namer.fresh(program.entry.param if same else "fragCoord")
        assign_to = namer.fresh((program.entry.out_name or "fragColor") if same else "fragColor")
        spatial, prologue = spatial_input(program, coord, namer)
        reads = {program.input: spatial}
        signature = f"void mainImage(out vec4 {assign_to}, in vec2 {coord})"
        result = as_vec4(result)
    else:
        assign_to = output_name(program, namer)
        sections += output_section(program, assign_to)
        if direct:
            reads = {node: node.attr for node in direct}
        else:
            spatial, prologue = spatial_input(program, "gl_FragCoord", namer)
            reads = {program.input: spatial}
        signature = "void main()"
        result = as_vec4(result)

    if preamble.strip():
        sections.append(preamble.rstrip("\n") + "\n")
    function = emit_function(signature, reads, result, program.names, notes,
                             namer, assign_to=assign_to, prologue=prologue)
    sections.append(function)
    return "\n".join(sections)
