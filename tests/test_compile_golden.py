"""Golden files of the compiler: the paper's Listings 1–3 and the step, ridges, pulse shaders.

For each: the emitted GLSL, the band-limited IR dump and the footprint dump, under
`tests/golden/`. Regenerate all of them with
`BANDLIMIT_BLESS=1 ./dev test tests/test_compile_golden.py` and review the diff.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from bandlimit.compiler import compile_program, dump_footprints
from bandlimit.front.glsl import load_shader
from bandlimit.glslang import errors
from bandlimit.ir.dump import dump_node
from bandlimit.rewrite.bandlimit import RewriteOptions
from bandlimit.shaders import builtin_path

GOLDEN = Path(__file__).resolve().parent / "golden"
BLESS = os.environ.get("BANDLIMIT_BLESS") == "1"
SHADERS = ["checker1", "checker2", "circles1", "step", "ridges", "pulse"]


def _outputs(name: str) -> dict[str, str]:
    path = builtin_path(name)
    assert path is not None
    program = load_shader(path)
    result = compile_program(program)
    rewritten = result.rewritten
    ir_text = dump_node(rewritten.result, rewritten.names, rewritten.notes)
    footprints = "".join(dump_footprints(program, RewriteOptions(footprint=f))
                         for f in ("jacobian", "paper"))
    return {f"{name}.bl.glsl": result.glsl, f"{name}.ir.txt": ir_text,
            f"{name}.footprint.txt": footprints}


@pytest.mark.parametrize("name", SHADERS)
def test_golden(name: str) -> None:
    for filename, text in _outputs(name).items():
        path = GOLDEN / filename
        if BLESS:
            GOLDEN.mkdir(exist_ok=True)
            path.write_text(text)
        assert path.exists(), f"missing golden {path}; run with BANDLIMIT_BLESS=1"
        assert text == path.read_text(), f"{filename} changed; review and bless"


@pytest.mark.parametrize("name", SHADERS)
def test_golden_glsl_validates(name: str) -> None:
    text = (GOLDEN / f"{name}.bl.glsl").read_text()
    wrapped = "#version 330\n" + text + "out vec4 o;\nvoid main() { o = vec4(shade_bl(gl_FragCoord.xy), 1.0); }\n"
    assert errors(wrapped) == []


def test_output_is_deterministic() -> None:
    assert _outputs("circles1") == _outputs("circles1")
