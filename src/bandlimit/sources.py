"""Shader files into the two forms the renderer draws: `shade(vec2 p)` and compiled `shade_bl`.

A user's shader of any kind (shade, Shadertoy `mainImage`, plain `main()`) goes through the
front end and is re-emitted as `shade(vec2 p)` with every uniform declared, so the renderer
draws every input on its own scene. A compiled file (`bandlimit compile` output) is drawn as it
is, through its `shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)`.

A shader over per-pixel inputs (`shade(vec3 p)`, a `main()` reading `in`/`varying` values)
becomes `RET shade(T X, ...)` and compiles to `RET shade_bl(T X, T dpdx, T dpdy, ...)`; the
renderer binds each parameter by its role on its scene (`bandlimit.inputs`), and an input a
scene cannot bind is a diagnostic at its declaration before anything is drawn.

This sits beside `compiler` (front end in, back end out), below `render`: the renderer draws
GLSL text and never parses a shader; `entry_kind` and `entry_inputs` are what it reads of the
compiler's output.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

from bandlimit.diagnostics import BandlimitError, Diagnostic, SourceFile, Span
from bandlimit.inputs import binding, unbound_hint

if TYPE_CHECKING:
    from bandlimit.ir.program import Program

EntryKind = Literal["shade", "shade_bl"]

# Screen-space shaders (docs/measurement.md, "Screen-space shaders on the plane"): one screen
# of SCREEN_RESOLUTION² pixels is one unit square of the plane, so `gl_FragCoord.xy /
# u_resolution` is the plane coordinate p itself. Square, so aspect corrections are identity.
SCREEN_RESOLUTION = 512.0
_RESOLUTION_NAMES = re.compile(r"\b(?:u_resolution|iResolution)\b")
_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)


def screen_space(source: str) -> bool:
    """Whether the shader reads its coordinate as screen pixels: it reads glslCanvas'
    `u_resolution` or Shadertoy's `iResolution` (outside comments), whatever its entry form."""
    return _RESOLUTION_NAMES.search(_COMMENTS.sub(" ", source)) is not None


def entry_kind(source: str) -> EntryKind:
    """`shade_bl` when the text defines the explicit-footprint entry point, else `shade`."""
    explicit = _EXPLICIT.search(source)
    return "shade_bl" if explicit else "shade"


_PRECISION = r"(?:(?:highp|mediump|lowp|in|const)\s+)*"
_PARAM = rf"{_PRECISION}(?:float|vec[234]|int|uint|[iu]vec[234])\s+\w+"
_EXPLICIT = re.compile(rf"\bshade_bl\s*\(\s*{_PARAM}\s*,")
_SIGNATURE = {kind: re.compile(rf"\b{kind}\s*\(((?:\s*{_PARAM}\s*,)*\s*{_PARAM}\s*)\)\s*\{{")
              for kind in ("shade", "shade_bl")}


@dataclass(frozen=True, slots=True)
class EntryInput:
    """One parameter of a shade-form entry point as written: `type name`."""

    type: str
    name: str


CLASSIC: dict[EntryKind, tuple[str, ...]] = {"shade": ("vec2",), "shade_bl": ("vec2",) * 3}


def entry_inputs(source: str) -> tuple[EntryInput, ...]:
    """The parameters of the shade-form entry point (`entry_kind`) of `source`: the classic
    signature where one is defined (`CLASSIC`), else the first definition with most parameters,
    so `shade_bl(p, dpdx, dpdy, ...)` wins over the drop-in `shade_bl(p, ...)`."""
    kind = entry_kind(source)
    found = [tuple(EntryInput(*part.split()[-2:]) for part in m.group(1).split(","))
             for m in _SIGNATURE[kind].finditer(_COMMENTS.sub(" ", source))]
    classic = tuple(EntryInput(t, n) for t, n in zip(CLASSIC[kind], ("p", "dpdx", "dpdy")))
    if not found or any(tuple(i.type for i in f) == CLASSIC[kind] for f in found):
        return classic
    return max(found, key=len)


def check_bindings(program: Program, scene: str = "plane") -> None:
    """A diagnostic, at its declaration, for each input of `program` that `scene` cannot bind
    (a coordinate program binds by construction)."""
    if not program.entry.varyings:
        return
    missing = [n for n in (program.input, *program.held)
               if binding(n.attr, n.type.glsl, scene) is None]
    if missing:
        raise BandlimitError([Diagnostic(
            f"the input '{n.attr}' ({n.type.glsl}) has no value on the {scene}: bandlimit can "
            "compile this shader but not render it", program.spans.get(n),
            unbound_hint(scene), path=None if n in program.spans else "<render>")
            for n in missing])


def _read(path: str | os.PathLike[str]) -> str:
    """The file's text, read as the front end reads a shader (size cap, no blocking on a FIFO,
    UTF-8 checked)."""
    from bandlimit.front.glsl.source import read_source

    return read_source(path).text


def is_compiled(path: str | os.PathLike[str]) -> bool:
    """Whether the file defines the explicit-footprint entry point `shade_bl(p, dpdx, dpdy)`."""
    return entry_kind(_read(path)) == "shade_bl"


def _shade_text(text: str, path: str | os.PathLike[str], entry: str | None) -> str:
    from bandlimit.back.glsl import EmitOptions, emit_program
    from bandlimit.front.glsl import parse_shader

    program = parse_shader(text, str(path), entry)
    check_bindings(program)
    return emit_program(program, EmitOptions(as_kind="shade"))


def shade_source(path: str | os.PathLike[str], entry: str | None = None) -> str:
    """The shader in `path`, validated and lowered, as GLSL defining `shade(vec2 p)`."""
    return _shade_text(_read(path), path, entry)


def _compiled_text(text: str, path: str | os.PathLike[str]) -> str:
    if entry_kind(text) != "shade_bl":
        raise BandlimitError([Diagnostic(
            "this is not a band-limited shader: it defines no shade_bl(vec2 p, vec2 "
            "dpdx, vec2 dpdy)",
            path=str(path), hint="write one with `bandlimit compile SHADER -o OUT.glsl`")])
    check_compiled_bindings(text, str(path))
    return text


def check_compiled_bindings(text: str, path: str, scene: str = "plane") -> None:
    """`check_bindings` for a compiled file: each unbindable parameter of its explicit
    `shade_bl` (the spatial input, then the held ones; not the derivatives) where it is written."""
    params = entry_inputs(text)
    if tuple(p.type for p in params) == CLASSIC["shade_bl"]:
        return
    missing = [p for p in (params[0], *params[3:]) if binding(p.name, p.type, scene) is None]
    if not missing:
        return
    source = SourceFile(path, text)
    signature = _EXPLICIT.search(_COMMENTS.sub(lambda m: " " * len(m.group()), text))
    start = signature.start() if signature else 0
    diagnostics = []
    for p in missing:
        found = re.compile(rf"\b{p.type}\s+{p.name}\b").search(text, start)
        at = found.start() if found else start
        line = text.count("\n", 0, at) + 1
        col = at - (text.rfind("\n", 0, at) + 1) + 1
        diagnostics.append(Diagnostic(
            f"the input '{p.name}' ({p.type}) has no value on the {scene}",
            Span(source, line, col, line, col + (found.end() - found.start() if found else 1)),
            unbound_hint(scene)))
    raise BandlimitError(diagnostics)


def compiled_source(path: str | os.PathLike[str]) -> str:
    """The text of a compiled file; a diagnostic if it lacks `shade_bl(p, dpdx, dpdy)`."""
    return _compiled_text(_read(path), path)


def render_source(path: str | os.PathLike[str], entry: str | None = None) -> str:
    """What `bandlimit render` draws: a compiled file as it is, any other shader in shade form.
    The file is read once (it may be a pipe)."""
    text = _read(path)
    if entry_kind(text) == "shade_bl":
        check_compiled_bindings(text, str(path))
        return text
    return _shade_text(text, path, entry)


_UNIFORM_DECLARATION = re.compile(r"\buniform\b([^;{]*);")
_NAME_BEFORE_ARRAY = re.compile(r"(\w+)\s*(?:\[[^\]]*\]\s*)*$")


def declared_uniforms(source: str) -> frozenset[str]:
    """The names of the uniforms `source` declares (outside comments): what --uniform and
    --texture may set."""
    names = set()
    for match in _UNIFORM_DECLARATION.finditer(_COMMENTS.sub(" ", source)):
        for declarator in match.group(1).split(","):
            found = _NAME_BEFORE_ARRAY.search(declarator.strip())
            if found:
                names.add(found.group(1))
    return frozenset(names)
