"""The renderer's programs as GLSL ES 3.00 for the WebGL2 viewer (`report.viewer`).

A pane of the viewer draws what `Renderer` draws: the same wrapper (`wrapper.fragment_program`)
around the same mains and sample block (`sampling`), with the `#version 330` prelude swapped
for GLSL ES 3.00's; the same Gaussian sample tables and rotation-hash seeds; and the scene's
views as data for the page's port of `View.camera`. Everything the page needs of the renderer
comes from here, so the renderer's internals stay inside this package.
"""

from __future__ import annotations

import base64
import re
from collections.abc import Sequence
from dataclasses import asdict
from typing import Any

import numpy as np

from bandlimit.back.glsl import version_header
from bandlimit.render.geometry import COVERED_SAMPLE
from bandlimit.render.sampling import (
    CENTER_MAIN,
    COVERED_SAMPLES_MAIN,
    MAX_SAMPLES_PER_DRAW,
    SAMPLES_DECLS,
    SAMPLES_MAIN,
    Sampling,
    hash_salt,
    sample_table,
)
from bandlimit.render.scene import SCENE, SCENE_VERSION, GeometryName, Scene, View
from bandlimit.render.wrapper import fragment_program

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
                      "void main() { blr_accumulate(); blr_color = vec4(blr_color.rgb / "
                      "blr_color.a, 1.0); }\n")
# On an object a missed sample adds nothing (`sampling`'s coverage): the pane shows the colour
# over black, the accumulated colour over the sample count (every weight is 1).
_COVERED_PANE_MAIN = COVERED_SAMPLE + """
void main() { blr_color = vec4(blr_sample(blr_ray(gl_FragCoord.xy)).rgb, 1.0); }
"""
_COVERED_SAMPLES_PANE_MAIN = ("\n#define main blr_accumulate\n" + COVERED_SAMPLES_MAIN
                              + "#undef main\nvoid main() { blr_accumulate(); blr_color = "
                              "vec4(blr_color.rgb / float(blr_count), 1.0); }\n")


def es_fragment(source: str, main: str, decls: str = "", geometry: GeometryName = "plane") -> str:
    """The renderer's wrapper around `source` as a GLSL ES 3.00 fragment shader."""
    text = fragment_program(source, main, decls, geometry)
    first, _, rest = text.partition("\n")
    if not first.startswith("#version"):
        raise AssertionError("the renderer's wrapper no longer starts with its #version line")
    return version_header("es300", samplers=True) + rest


# A compiled plain fragment shader keeps its `out vec4 NAME;`: GLSL ES wants a location on
# every output once there are two, so beside the wrapper's own output it becomes a plain
# global (the renamed main() that writes it is never called).
_OUTPUT = re.compile(r"^([ \t]*)(?:layout\s*\([^)]*\)\s*)?out\s+"
                     r"((?:(?:highp|mediump|lowp)\s+)?vec4\s+\w+\s*;)", re.MULTILINE)


def demote_outputs(source: str) -> str:
    """`source` with its global `out vec4 NAME;` declarations as plain globals (lines kept)."""
    return _OUTPUT.sub(r"\1\2", source)


def pane_programs(original: str, candidate: str, geometry: GeometryName = "plane"
                  ) -> dict[str, str]:
    """The fragment shader of every pane (`original` in shade form, `candidate` compiled)."""
    decls = SAMPLES_DECLS.replace("BLR_CAPACITY", str(TABLE_CAPACITY))
    plane = geometry == "plane"
    centre = CENTER_MAIN if plane else _COVERED_PANE_MAIN
    samples = _SAMPLES_PANE_MAIN if plane else _COVERED_SAMPLES_PANE_MAIN
    return {"original": es_fragment(original, centre, geometry=geometry),
            "ours": es_fragment(demote_outputs(candidate), centre, geometry=geometry),
            "supersampled": es_fragment(original, samples, decls, geometry)}


def scene_constants(scene: Scene = SCENE) -> dict[str, Any]:
    """`render/scene.py`'s definitions as the page's JavaScript reads them."""
    views = scene.views("all")
    return {"version": SCENE_VERSION, "resolution": scene.resolution, "train": len(scene.train),
            "views": [_view_json(v) for v in views]}


def _view_json(view: View) -> dict[str, Any]:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(view).items()}


def sample_tables(choices: Sequence[int], seed: int = 0) -> dict[str, Any]:
    """Per sample count: the renderer's Gaussian offset sets (as many as fit the block) and
    rotation-hash seed. Up to 16 spp this is the renderer's whole table, so the pane draws
    the very samples `Renderer` does."""
    tables = {}
    for n in choices:
        if n > min(TABLE_CAPACITY, MAX_SAMPLES_PER_DRAW):
            raise ValueError("a pane takes at most "
                             f"{min(TABLE_CAPACITY, MAX_SAMPLES_PER_DRAW)} samples")
        sampling = Sampling("gaussian", n, seed)
        table = sample_table(sampling)[: max(1, TABLE_CAPACITY // n)]
        tables[str(n)] = {"sets": int(table.shape[0]), "salt": hash_salt(sampling),
                          "data": _b64(np.ascontiguousarray(table, dtype="<f4").tobytes())}
    return tables


def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")
