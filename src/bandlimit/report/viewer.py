"""The live viewer: one self-contained WebGL2 page, the original and ours side by side.

Three panes on the evaluation plane under one shared camera: the original at 1 sample per
pixel (the pixel centre), ours (the band-limited shader) at 1 spp, and the original with N
Gaussian samples per pixel. The fragment programs are the renderer's own
(`render.wrapper.fragment_program` around the same mains and sample tables as
`render.sampling`), with the `#version 330` prelude swapped for GLSL ES 3.00's, so a pane
shows what `bandlimit render` draws for the same view. The page's camera is a JavaScript port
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
import re
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from html import escape
from importlib import resources
from pathlib import Path
from string import Template
from typing import Any

import numpy as np

from bandlimit.back.glsl.program import version_header
from bandlimit.diagnostics import BandlimitError, Diagnostic, SourceFile, Span
from bandlimit.files import write_atomic
from bandlimit.glslang import errors
from bandlimit.render.quad import UniformValue
# the renderer's own mains and sample block, so the page draws exactly what the renderer draws
from bandlimit.render.sampling import (
    CENTER_MAIN, MAX_SAMPLES_PER_DRAW, SAMPLES_DECLS, SAMPLES_MAIN, Sampling, hash_salt, sample_table,
)
from bandlimit.render.scene import SCENE, SCENE_VERSION, Scene, View
from bandlimit.render.wrapper import fragment_program, shadertoy_uniforms

PANES = ("original", "ours", "supersampled")
SPP_CHOICES = (2, 4, 8, 16, 32, 64)
# vec4 entries of the sample block: 16 KiB, the size every WebGL2 device must support
TABLE_CAPACITY = 1024

VERTEX_SHADER = """#version 300 es
// One full-screen triangle from the vertex index; no vertex buffers.
void main() {
    vec2 pos = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(pos, 0.0, 1.0);
}
"""

# The renderer's sample loop accumulates (Σ w·rgb, Σ w) over additive draws; a pane takes all
# its samples in one draw and divides at once.
_SAMPLES_PANE_MAIN = ("\n#define main blr_accumulate\n" + SAMPLES_MAIN + "#undef main\n"
                      "void main() { blr_accumulate(); blr_color = vec4(blr_color.rgb / blr_color.a, 1.0); }\n")


@dataclass(frozen=True)
class ViewerOptions:
    spp: int = 16  # the supersampled pane's initial sample count (one of SPP_CHOICES)
    resolution: int = SCENE.resolution  # each pane's width and height in pixels
    view: int = 0  # the initial view: 0-4 training, 5-9 validation
    uniforms: Mapping[str, UniformValue] = field(default_factory=dict)
    textures: Mapping[str, np.ndarray] = field(default_factory=dict)  # RGBA, row 0 at the top


def es_fragment(source: str, main: str, decls: str = "") -> str:
    """The renderer's wrapper around `source` as a GLSL ES 3.00 fragment shader."""
    text = fragment_program(source, main, decls)
    first, _, rest = text.partition("\n")
    if not first.startswith("#version"):
        raise AssertionError("the renderer's wrapper no longer starts with its #version line")
    return version_header("es300", samplers=True) + rest


# A compiled plain fragment shader keeps its `out vec4 NAME;`: GLSL ES wants a location on
# every output once there are two, so beside the wrapper's own output it becomes a plain
# global (the renamed main() that writes it is never called).
_OUTPUT = re.compile(r"^([ \t]*)(?:layout\s*\([^)]*\)\s*)?out\s+((?:(?:highp|mediump|lowp)\s+)?vec4\s+\w+\s*;)",
                     re.MULTILINE)


def demote_outputs(source: str) -> str:
    """`source` with its global `out vec4 NAME;` declarations as plain globals (lines kept)."""
    return _OUTPUT.sub(r"\1\2", source)


def pane_programs(original: str, candidate: str) -> dict[str, str]:
    """The fragment shader of every pane (`original` in shade form, `candidate` compiled)."""
    decls = SAMPLES_DECLS.replace("BLR_CAPACITY", str(TABLE_CAPACITY))
    return {"original": es_fragment(original, CENTER_MAIN),
            "ours": es_fragment(demote_outputs(candidate), CENTER_MAIN),
            "supersampled": es_fragment(original, _SAMPLES_PANE_MAIN, decls)}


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


def scene_constants(scene: Scene = SCENE) -> dict[str, Any]:
    """`render/scene.py`'s definitions as the page's JavaScript reads them."""
    views = scene.views("all")
    return {"version": SCENE_VERSION, "resolution": scene.resolution, "train": len(scene.train),
            "views": [_view_json(v) for v in views]}


def _view_json(view: View) -> dict[str, Any]:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(view).items()}


def sample_tables(choices: Sequence[int] = SPP_CHOICES, seed: int = 0) -> dict[str, Any]:
    """Per sample count: the renderer's Gaussian offset sets (as many as fit the block) and
    rotation-hash seed. Up to 16 spp this is the renderer's whole table, so the pane draws
    the very samples `Renderer` does."""
    tables = {}
    for n in choices:
        if n > min(TABLE_CAPACITY, MAX_SAMPLES_PER_DRAW):
            raise ValueError(f"a pane takes at most {min(TABLE_CAPACITY, MAX_SAMPLES_PER_DRAW)} samples")
        sampling = Sampling("gaussian", n, seed)
        table = sample_table(sampling)[: max(1, TABLE_CAPACITY // n)]
        tables[str(n)] = {"sets": int(table.shape[0]), "salt": hash_salt(sampling),
                          "data": _b64(np.ascontiguousarray(table, dtype="<f4").tobytes())}
    return tables


def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


def _uniform_table(options: ViewerOptions) -> dict[str, list[float]]:
    """Shadertoy's and glslCanvas' still-frame inputs, then the user's values (which win).
    The page sets each uniform the program declares, cut to its number of components."""
    size = options.resolution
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
            raise ValueError(f"a texture must be an (height, width, 4) RGBA array, not {rgba.shape}")
        if rgba.dtype != np.uint8:
            rgba = np.rint(np.clip(rgba, 0.0, 1.0) * 255.0).astype(np.uint8)
        # rows bottom to top: texture coordinate y = 0 is the image's bottom row, as the renderer
        out[name] = {"width": int(rgba.shape[1]), "height": int(rgba.shape[0]),
                     "data": _b64(np.ascontiguousarray(rgba[::-1]).tobytes())}
    return out


def viewer_page(original: str, candidate: str, *, title: str,
                options: ViewerOptions = ViewerOptions(), candidate_path: str = "<compiled>") -> str:
    """The complete page for `original` (shade form) and `candidate` (defines shade_bl)."""
    if options.spp not in SPP_CHOICES:
        raise BandlimitError([Diagnostic(f"--spp must be one of {', '.join(map(str, SPP_CHOICES))}, "
                                         f"not {options.spp}", path="<arguments>")])
    views = SCENE.views("all")
    if not 0 <= options.view < len(views):
        raise BandlimitError([Diagnostic(f"--view must be 0..{len(views) - 1} (0-4 train, 5-9 "
                                         f"validation), not {options.view}", path="<arguments>")])
    programs = pane_programs(original, candidate)
    check_programs(programs, candidate, candidate_path)
    data = {
        "title": title, "resolution": options.resolution, "scene": scene_constants(),
        "view": options.view, "spp": options.spp, "capacity": TABLE_CAPACITY,
        "vertex": VERTEX_SHADER, "fragments": programs, "tables": sample_tables(),
        "uniforms": _uniform_table(options), "textures": _texture_table(options.textures),
    }
    files = resources.files("bandlimit.report")
    template = Template(files.joinpath("viewer.html").read_text("utf-8"))
    # `</` cannot end the script element early once escaped; JSON reads `<\/` as `</`
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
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
    from bandlimit.render.source import compiled_source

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
