"""The band-limited output: helpers, `shade_bl(p, dpdx, dpdy)` and the entry points of the input.

Every output holds the general `RET shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)` (explicit footprint:
ray differentials, compute, our renderer), then the form of the input's entry point:

- `shade`: `RET shade_bl(vec2 p)`, which passes `dFdx(p)`, `dFdy(p)`;
- `mainImage`: `mainImage_bl(out vec4, in vec2)` and a `mainImage` that calls it, so the file
  drops into Shadertoy; the footprint of `fragCoord` is one pixel (constant derivatives);
- `main`: a complete fragment shader whose `main()` calls `shade_bl(gl_FragCoord.xy, ...)`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from bandlimit.back.glsl.emit import declaration, emit_function
from bandlimit.back.glsl.program import (
    EmitOptions,
    as_vec4,
    global_namer,
    head_sections,
    output_name,
    spatial_input,
)
from bandlimit.ir.node import Node
from bandlimit.ir.program import Program

IDENTITY_DERIVATIVES = ("vec2(1.0, 0.0)", "vec2(0.0, 1.0)")


def emit_bandlimited(program: Program, result: Node, dpdx: Node, dpdy: Node, *,
                     options: EmitOptions = EmitOptions(), helpers: str = "",
                     notes: Mapping[Node, str] | None = None,
                     extra_uniforms: Sequence[Node] = (), header: str = "") -> str:
    """The whole band-limited GLSL file for `program` whose band-limited value is `result`,
    a DAG over `program.input`, `dpdx` and `dpdy`."""
    kind = options.as_kind or program.entry.kind
    fixed = ("shade_bl", "mainImage_bl", "mainImage", "main")
    namer = global_namer(program, helpers, [u.attr for u in extra_uniforms] + list(fixed))
    sections = head_sections(program, options,
                             [declaration(u.type, u.attr) for u in extra_uniforms])
    if header:  # after `#version`, which must come first
        sections.insert(1 if sections and sections[0].startswith("#version") else 0, header)
    out_name = None
    if kind == "main":
        out_name = output_name(program, namer)
        sections.append(f"out vec4 {out_name};\n")
    if helpers.strip():
        sections.append(helpers.rstrip("\n") + "\n")

    body_namer = namer.scope()
    p, dx, dy = (body_namer.reserve(n) for n in ("p", "dpdx", "dpdy"))
    spatial, prologue = spatial_input(program, p, body_namer)
    ret = result.type.glsl
    sections.append(emit_function(
        f"{ret} shade_bl(vec2 {p}, vec2 {dx}, vec2 {dy})",
        {program.input: spatial, dpdx: dx, dpdy: dy}, result, program.names, notes, body_namer,
        prologue=prologue))
    sections.append(_entry(kind, ret, program, out_name))
    return "\n".join(sections)


def _color(ret: str, value: str) -> str:
    return {"float": f"vec4(vec3({value}), 1.0)", "vec3": f"vec4({value}, 1.0)"}.get(ret, value)


def _entry(kind: str, ret: str, program: Program, out_name: str | None) -> str:
    ix, iy = IDENTITY_DERIVATIVES
    if kind == "shade":
        return (f"{ret} shade_bl(vec2 p) {{\n"
                f"    return shade_bl(p, dFdx(p), dFdy(p));\n}}\n")
    if kind == "mainImage":
        color = (program.entry.out_name if program.entry.kind == "mainImage"
                 and program.entry.out_name else "fragColor")
        coord = program.entry.param if program.entry.kind == "mainImage" else "fragCoord"
        value = _color(ret, f"shade_bl({coord}, {ix}, {iy})")
        return (f"void mainImage_bl(out vec4 {color}, in vec2 {coord}) {{\n"
                f"    {color} = {value};\n}}\n\n"
                f"void mainImage(out vec4 {color}, in vec2 {coord}) {{\n"
                f"    mainImage_bl({color}, {coord});\n}}\n")
    value = _color(ret, f"shade_bl(gl_FragCoord.xy, {ix}, {iy})")
    return f"void main() {{\n    {out_name} = {value};\n}}\n"


__all__ = ["emit_bandlimited", "as_vec4"]
