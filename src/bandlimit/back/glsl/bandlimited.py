"""The band-limited output: helpers, `shade_bl(p, dpdx, dpdy)` and the entry points of the input.

Every output holds the general `RET shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)` (explicit footprint:
ray differentials, compute, our renderer), then the form of the input's entry point:

- `shade`: `RET shade_bl(vec2 p)`, which passes `dFdx(p)`, `dFdy(p)`;
- `mainImage`: `mainImage_bl(out vec4, in vec2)` and a `mainImage` that calls it, so the file
  drops into Shadertoy; the footprint of `fragCoord` is one pixel (constant derivatives);
- `main`: a complete fragment shader whose `main()` calls `shade_bl(gl_FragCoord.xy, ...)`.

Over direct inputs (`program.direct_inputs`: `shade(vec3 p)`, a `main()` reading varyings) the
explicit entry is `RET shade_bl(T X, T dpdx, T dpdy, T2 H1, ...)`: the spatial input `X` by its
own name and type, its screen derivatives, then each held input by value. The drop-in forms call
it with `dFdx(X)`, `dFdy(X)`: `RET shade_bl(T X, T2 H1, ...)` for `shade`, and a `main()` with
the input's own `in`/`varying` declarations and output for `main`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from bandlimit.back.glsl.emit import declaration, emit_function
from bandlimit.back.glsl.program import (
    EmitOptions,
    as_vec4,
    direct_inputs,
    global_namer,
    head_sections,
    input_parameters,
    output_name,
    output_section,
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
    direct = direct_inputs(program)
    # The varyings stay out of the namer: shade_bl's parameters take their names (hiding the
    # globals, which only main() reads), so the explicit entry reads `shade_bl(vec2 vUv, ...)`.
    namer = global_namer(program, helpers, [u.attr for u in extra_uniforms] + list(fixed))
    sections = head_sections(program, options,
                             [declaration(u.type, u.attr) for u in extra_uniforms])
    if header:  # after `#version`, which must come first
        sections.insert(1 if sections and sections[0].startswith("#version") else 0, header)
    out_name = None
    if kind == "main":
        out_name = output_name(program, namer)
        sections += output_section(program, out_name)
    if helpers.strip():
        sections.append(helpers.rstrip("\n") + "\n")

    body_namer = namer.scope()
    ret = result.type.glsl
    if direct:
        params, reads = input_parameters(direct, body_namer)
        dx, dy = (body_namer.fresh(n) for n in ("dpdx", "dpdy"))
        params[1:1] = [f"{dpdx.type.glsl} {dx}", f"{dpdy.type.glsl} {dy}"]
        sections.append(emit_function(
            f"{ret} shade_bl({', '.join(params)})", {**reads, dpdx: dx, dpdy: dy}, result,
            program.names, notes, body_namer))
        sections.append(_direct_entry(kind, ret, direct, out_name))
        return "\n".join(sections)
    p, dx, dy = (body_namer.reserve(n) for n in ("p", "dpdx", "dpdy"))
    spatial, prologue = spatial_input(program, p, body_namer)
    sections.append(emit_function(
        f"{ret} shade_bl(vec2 {p}, vec2 {dx}, vec2 {dy})",
        {program.input: spatial, dpdx: dx, dpdy: dy}, result, program.names, notes, body_namer,
        prologue=prologue))
    sections.append(_entry(kind, ret, program, out_name))
    return "\n".join(sections)


def _direct_entry(kind: str, ret: str, inputs: Sequence[Node], out_name: str | None) -> str:
    """The drop-in entry of a direct-input program: hardware derivatives of the spatial input
    (taken in `main()` or the caller's uniform control flow), held inputs passed on."""
    spatial = inputs[0].attr
    held = [n.attr for n in inputs[1:]]
    args = ", ".join([spatial, f"dFdx({spatial})", f"dFdy({spatial})", *held])
    if kind == "shade":
        params = ", ".join(f"{n.type.glsl} {n.attr}" for n in inputs)
        return f"{ret} shade_bl({params}) {{\n    return shade_bl({args});\n}}\n"
    if kind != "main":
        raise ValueError("a program over in/varying inputs has no mainImage form")
    return f"void main() {{\n    {out_name} = {_color(ret, f'shade_bl({args})')};\n}}\n"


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
