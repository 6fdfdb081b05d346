"""Shader files into the two forms the renderer draws: `shade(vec2 p)` and compiled `shade_bl`.

A user's shader of any kind (shade, Shadertoy `mainImage`, plain `main()`) goes through the
front end and is re-emitted as `shade(vec2 p)` with every uniform declared, so the renderer
draws every input on its own scene. A compiled file (`bandlimit compile` output) is drawn as it
is, through its `shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)`.

This sits beside `compiler` (front end in, back end out), below `render`: the renderer draws
GLSL text and never parses a shader; `entry_kind` is what it reads of the compiler's output.
"""

from __future__ import annotations

import os
import re
from typing import Literal

from bandlimit.diagnostics import BandlimitError, Diagnostic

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
    explicit = re.search(r"\bshade_bl\s*\(\s*(highp\s+)?vec2\s+\w+\s*,", source)
    return "shade_bl" if explicit else "shade"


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

    return emit_program(parse_shader(text, str(path), entry), EmitOptions(as_kind="shade"))


def shade_source(path: str | os.PathLike[str], entry: str | None = None) -> str:
    """The shader in `path`, validated and lowered, as GLSL defining `shade(vec2 p)`."""
    return _shade_text(_read(path), path, entry)


def _compiled_text(text: str, path: str | os.PathLike[str]) -> str:
    if entry_kind(text) != "shade_bl":
        raise BandlimitError([Diagnostic(
            "this is not a band-limited shader: it defines no shade_bl(vec2 p, vec2 "
            "dpdx, vec2 dpdy)",
            path=str(path), hint="write one with `bandlimit compile SHADER -o OUT.glsl`")])
    return text


def compiled_source(path: str | os.PathLike[str]) -> str:
    """The text of a compiled file; a diagnostic if it lacks `shade_bl(p, dpdx, dpdy)`."""
    return _compiled_text(_read(path), path)


def render_source(path: str | os.PathLike[str], entry: str | None = None) -> str:
    """What `bandlimit render` draws: a compiled file as it is, any other shader in shade form.
    The file is read once (it may be a pipe)."""
    text = _read(path)
    return text if entry_kind(text) == "shade_bl" else _shade_text(text, path, entry)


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
