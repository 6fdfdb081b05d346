"""Every valid corpus shader lowers to a well-formed program; the front end's own valid
shaders (tests/front/valid) also compute on the IR what llvmpipe computes from the source."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent / "front"))
from ir_eval import evaluate, gpu_image, input_value  # noqa: E402

from bandlimit.front.glsl import load_shader  # noqa: E402
from bandlimit.ir import topological, verify  # noqa: E402

TESTS = Path(__file__).resolve().parent
SHARED = sorted((TESTS / "corpus" / "valid").glob("*.glsl"))
OWN = sorted((TESTS / "front" / "valid").glob("*.glsl"))
SIZE = 6
UNIFORMS = {"iResolution": (24.0, 24.0, 1.0), "u_resolution": (24.0, 24.0), "iTime": 0.7,
            "u_time": 0.7, "iMouse": (3.0, 4.0, 0.0, 0.0), "u_scale": 3.0, "u_tint": (0.9, 0.6, 0.3)}


@pytest.mark.parametrize("path", SHARED + OWN, ids=[p.stem for p in SHARED + OWN])
def test_valid_shader_lowers(path: Path) -> None:
    prog = load_shader(path)
    verify(prog)
    assert prog.entry.name in prog.functions
    assert prog.result.type == prog.entry.result_type
    inputs = [n for n in topological(prog.result) if n.op == "input"]
    assert all(n is prog.input for n in inputs)


@pytest.mark.parametrize("path", OWN, ids=[p.stem for p in OWN])
def test_own_valid_shader_matches_gpu(path: Path) -> None:
    src = path.read_text()
    prog = load_shader(path)
    coord = "gl_FragCoord.xy / 1.5" if prog.entry.kind == "shade" else "gl_FragCoord.xy * 4.0"
    img = gpu_image(src, prog.entry, SIZE, coord, UNIFORMS)
    width = prog.result.type.components
    for row in range(SIZE):
        for col in range(SIZE):
            xy = (col + 0.5, row + 0.5)
            at = (xy[0] / 1.5, xy[1] / 1.5) if prog.entry.kind == "shade" else (xy[0] * 4.0, xy[1] * 4.0)
            got = evaluate(prog.result, {**UNIFORMS, **input_value(prog.entry, at)})
            want = img[row, col, :width]
            assert np.allclose(got, want, rtol=1e-4, atol=2e-4), (path.stem, at, got, want)
