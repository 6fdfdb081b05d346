"""Every corpus shader band-limits to GLSL that validates and renders without NaN.

Both footprint models, every entry form (the input's own and the `shade_bl` form the renderer
draws). Renders use the plane scene of `render/scene.py` at a small size: what is checked here is
that the output is well-formed everywhere on the plane, from magnification to the horizon.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bandlimit.back.glsl.emit import declaration
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.glslang import errors
from bandlimit.ir import SAMPLER2D
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE
from bandlimit.rewrite.bandlimit import RewriteOptions

ROOT = Path(__file__).resolve().parents[1]
CORPUS = sorted((ROOT / "tests" / "corpus" / "valid").glob("*.glsl"))
BUILTIN = sorted((ROOT / "src" / "bandlimit" / "shaders").glob("*.glsl"))
UNIFORMS = {"iTime": 1.3, "u_time": 1.3, "u_scale": 3.0, "u_tint": (0.9, 0.6, 0.3),
            "u_resolution": (64.0, 64.0)}
TEXTURE = np.random.default_rng(20150901).random((64, 64, 4)).astype("f4")


def standalone(text: str, program, shade_form: bool) -> str:  # type: ignore[no-untyped-def]
    """Compiled `shade`/`mainImage` text completed into a fragment shader for glslang."""
    kind = "shade" if shade_form else program.entry.kind
    if kind == "main":
        return text
    head = "" if "#version" in text else "#version 330\n"
    implicit = "".join(f"uniform {declaration(u.type, u.name)};\n" for u in program.uniforms
                       if not u.declared and not shade_form)
    if kind == "mainImage":
        main = "out vec4 o_;\nvoid main() { mainImage(o_, gl_FragCoord.xy); }\n"
    else:
        value = "shade_bl(gl_FragCoord.xy)"
        color = {"float": f"vec4({value})", "vec3": f"vec4({value}, 1.0)"}.get(program.result.type.glsl, value)
        main = f"out vec4 o_;\nvoid main() {{ o_ = {color}; }}\n"
    return head + implicit + text + main


@pytest.mark.parametrize("footprint", ["jacobian", "paper"])
@pytest.mark.parametrize("path", CORPUS + BUILTIN, ids=lambda p: p.stem)
def test_compiles_validates_and_renders_finite(path: Path, footprint: str) -> None:
    program = load_shader(path)
    rewrite = RewriteOptions(footprint=footprint)  # type: ignore[arg-type]
    for shade_form in (False, True):
        for target in ("glsl330", "es300"):
            result = compile_program(program, CompileOptions(rewrite=rewrite, as_shade=shade_form,
                                                             target=target))
            text = standalone(result.glsl, program, shade_form)
            if target == "es300" and "#version" not in result.glsl:
                text = text.replace("#version 330\n", "#version 300 es\nprecision highp float;\n"
                                    "precision highp int;\nprecision highp sampler2D;\n", 1)
            assert errors(text) == [], text
    shade = compile_program(program, CompileOptions(rewrite=rewrite, as_shade=True)).glsl
    textures = {u.name: TEXTURE for u in program.uniforms if u.type == SAMPLER2D}
    renderer = Renderer(shade, 64, uniforms=UNIFORMS, textures=textures)
    for view in (SCENE.views("train")[0], SCENE.views("validation")[4]):
        image = renderer.render(view, Sampling())
        assert np.isfinite(image).all(), f"NaN/Inf in {np.count_nonzero(~np.isfinite(image))} values"
