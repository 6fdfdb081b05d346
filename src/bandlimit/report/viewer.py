"""The live viewer: one self-contained WebGL2 page, the original and ours side by side.

Three panes on the evaluation plane under one shared camera: the original at 1 sample per
pixel (the pixel centre), ours (the band-limited shader) at 1 spp, and the original with N
Gaussian samples per pixel. The fragment programs and sample tables are the renderer's own
in GLSL ES 3.00 (`render.webgl`), so a pane shows what `bandlimit render` draws for the same
view. The page's camera is a JavaScript port
of `View.camera` fed with the constants of `render/scene.py` written into the page, so there
is one definition of the scene. Everything is inline: no network, no external scripts.

Ours is `compile_program(..., CompileOptions(target="es300", as_shade=True))` of the input,
or, with `tuned`, the `shade_bl(p, dpdx, dpdy)` of a compiled or tuned file as it is: its
body is the same for either target, and every pane program is checked with glslangValidator
as GLSL ES 3.00, so a file that is not valid ES ends in a diagnostic, not a blank pane.
"""

from __future__ import annotations

import base64
import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from html import escape
from importlib import resources
from pathlib import Path
from string import Template
from typing import Any

import numpy as np

from bandlimit.defaults import BASELINE_SPP
from bandlimit.diagnostics import BandlimitError, Diagnostic, SourceFile, Span
from bandlimit.files import write_atomic
from bandlimit.glslang import errors
from bandlimit.render.quad import UniformValue
from bandlimit.render.scene import SCENE, GeometryName, is_mesh, scene_for

# the renderer's own programs and sample tables, so the page draws exactly what the renderer draws
from bandlimit.render.webgl import (
    TABLE_CAPACITY,
    VERTEX_SHADER,
    pane_programs,
    sample_tables,
    scene_constants,
)
from bandlimit.render.wrapper import shadertoy_uniforms
from bandlimit.sources import SCREEN_RESOLUTION

PANES = ("original", "ours", "supersampled")
SPP_CHOICES = (2, 4, 8, 16, 32, 64)


@dataclass(frozen=True)
class ViewerOptions:
    spp: int = BASELINE_SPP  # the supersampled pane's initial sample count (one of SPP_CHOICES)
    resolution: int = SCENE.resolution  # each pane's width and height in pixels
    view: int = 0  # the initial view: 0-4 training, 5-9 validation
    uniforms: Mapping[str, UniformValue] = field(default_factory=dict)
    textures: Mapping[str, np.ndarray] = field(default_factory=dict)  # RGBA, row 0 at the top
    geometry: GeometryName = "plane"  # the surface (`render.scene.scene_for`)


def check_programs(programs: Mapping[str, str], candidate: str, candidate_path: str) -> None:
    """glslangValidator on every pane; an error in ours' text is the user's (a tuned file)."""
    for pane, text in programs.items():
        found = errors(text)
        if not found:
            continue
        # `#line 1 0` precedes the user's text: source 0 after it is the shader's own lines
        if pane == "ours" and found[0].source == 0:
            file = SourceFile(candidate_path, candidate)
            diags = [Diagnostic(f"not valid GLSL ES 3.00 for the WebGL viewer: {m.text}",
                                Span(file, m.line, 1) if m.line else None,
                                hint="write the band-limited shader with `--target es300`",
                                path=candidate_path) for m in found[:5]]
            raise BandlimitError(diags)
        raise RuntimeError(f"viewer pane {pane}: the generated program does not validate: "
                           f"{found[0].source}:{found[0].line}: {found[0].text}\n{text}")


def _uniform_table(options: ViewerOptions) -> dict[str, list[float]]:
    """Shadertoy's and glslCanvas' still-frame inputs, then the user's values (which win).
    The page sets each uniform the program declares, cut to its number of components."""
    # only screen-space shaders read the resolution: they see the renderer's fixed screen
    size = int(SCREEN_RESOLUTION)
    values: dict[str, Any] = dict(shadertoy_uniforms(size, size))
    values.update({"u_resolution": (float(size), float(size), 1.0), "u_time": 0.0,
                   "u_mouse": (0.0, 0.0, 0.0, 0.0)})
    values.update(options.uniforms)
    return {name: np.asarray(v, dtype=np.float64).ravel().tolist() for name, v in values.items()}


def _texture_table(textures: Mapping[str, np.ndarray]) -> dict[str, Any]:
    out = {}
    for name, image in textures.items():
        rgba = np.asarray(image)
        if rgba.ndim != 3 or rgba.shape[2] != 4:
            raise ValueError("a texture must be an (height, width, 4) RGBA array, "
                             f"not {rgba.shape}")
        if rgba.dtype != np.uint8:
            rgba = np.rint(np.clip(rgba, 0.0, 1.0) * 255.0).astype(np.uint8)
        # rows bottom to top: texture coordinate y = 0 is the image's bottom row, as the renderer
        data = base64.b64encode(np.ascontiguousarray(rgba[::-1]).tobytes()).decode("ascii")
        out[name] = {"width": int(rgba.shape[1]), "height": int(rgba.shape[0]), "data": data}
    return out


def viewer_page(original: str, candidate: str, *, title: str,
                options: ViewerOptions = ViewerOptions(),
                candidate_path: str = "<compiled>") -> str:
    """The complete page for `original` (shade form) and `candidate` (defines shade_bl)."""
    if options.spp not in SPP_CHOICES:
        raise BandlimitError([Diagnostic("--spp must be one of "
                                         f"{', '.join(map(str, SPP_CHOICES))}, "
                                         f"not {options.spp}", path="<arguments>")])
    if is_mesh(options.geometry):  # the page draws full-screen rays: no vertex buffers yet
        raise BandlimitError([Diagnostic(
            f"the viewer cannot draw a mesh ({options.geometry}) yet", path="<arguments>",
            hint="render, eval, tune and bench take --geometry FILE.obj; the viewer takes "
                 "plane, sphere, hyperboloid or torus")])
    scene = scene_for(options.geometry)
    views = scene.views("all")
    if not 0 <= options.view < len(views):
        raise BandlimitError([Diagnostic(f"--view must be 0..{len(views) - 1} (0-4 train, 5-9 "
                                         f"validation), not {options.view}", path="<arguments>")])
    programs = pane_programs(original, candidate, options.geometry)
    check_programs(programs, candidate, candidate_path)
    data = {
        "title": title, "resolution": options.resolution, "scene": scene_constants(scene),
        "view": options.view, "spp": options.spp, "capacity": TABLE_CAPACITY,
        "vertex": VERTEX_SHADER, "fragments": programs, "tables": sample_tables(SPP_CHOICES),
        "uniforms": _uniform_table(options), "textures": _texture_table(options.textures),
    }
    files = resources.files("bandlimit.report")
    template = Template(files.joinpath("viewer.html").read_text("utf-8"))
    # every `<` as `\u003c` (JSON reads it back as `<`): neither `</script>` nor `<!--` (which
    # puts the HTML tokenizer in the script's escaped state, so the element never ends) survive
    payload = json.dumps(data, separators=(",", ":")).replace("<", "\\u003c")
    script = files.joinpath("viewer.js").read_text("utf-8")
    if "</script" in script.lower():
        raise AssertionError("viewer.js must not contain a closing script tag")
    return template.substitute(title=escape(title), data=payload, script=script,
                               source=escape(candidate), original=escape(original))


def build_viewer(shader: str | os.PathLike[str], tuned: str | os.PathLike[str] | None = None, *,
                 entry: str | None = None, options: ViewerOptions = ViewerOptions()) -> str:
    """The page for the shader file `shader`: ours is its `compile` output, or `tuned`'s."""
    from bandlimit.back.glsl import EmitOptions, emit_program
    from bandlimit.compiler import CompileOptions, compile_program
    from bandlimit.front.glsl import load_shader
    from bandlimit.sources import compiled_source

    program = load_shader(shader, entry=entry)
    samplers = [u.name for u in program.uniforms if u.type.scalar == "sampler2D"]
    missing = [name for name in samplers if name not in options.textures]
    if missing:
        raise BandlimitError([Diagnostic(
            f"the shader samples {', '.join(missing)} but no texture was given for it",
            path=str(shader), hint="give an RGBA image per sampler: --texture NAME=image.png")])
    original = emit_program(program, EmitOptions(target="es300", as_kind="shade"))
    if tuned is not None:
        candidate, where = compiled_source(tuned), str(tuned)
    else:
        compiled = compile_program(program, CompileOptions(target="es300", as_shade=True))
        candidate, where = compiled.glsl, "<compiled>"
    title = f"bandlimit view: {Path(shader).stem}" + (f" ({Path(tuned).name})" if tuned else "")
    return viewer_page(original, candidate, title=title, options=options, candidate_path=where)


def write_viewer(shader: str | os.PathLike[str], output: str | os.PathLike[str],
                 tuned: str | os.PathLike[str] | None = None, *, entry: str | None = None,
                 options: ViewerOptions = ViewerOptions()) -> Path:
    """Write `build_viewer`'s page to `output` (atomically, never over an input)."""
    inputs = [shader] + ([tuned] if tuned is not None else [])
    page = build_viewer(shader, tuned, entry=entry, options=options)
    return write_atomic(output, page, inputs=inputs)
