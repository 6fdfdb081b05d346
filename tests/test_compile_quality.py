"""Issue 5's quality bars, measured with the evaluation protocol (256², training views,
2048-spp ground truth): L2 of the `compile` output over L2 of 16 Gaussian samples per pixel.
Run times are reported by `bandlimit eval`, not asserted here."""

from __future__ import annotations

import pytest

from bandlimit.compiler import compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.evaluate import evaluate
from bandlimit.sources import shade_source
from bandlimit.compiler import CompileOptions
from bandlimit.shaders import builtin_path

BARS = {"step": 0.3, "ridges": 0.3, "pulse": 0.3, "checker1": 0.3, "checker2": 0.8}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(BARS))
def test_compile_beats_16spp_by_the_bar(name: str) -> None:
    path = builtin_path(name)
    assert path is not None
    compiled = compile_program(load_shader(path), CompileOptions(as_shade=True)).glsl
    result = evaluate(shade_source(path), compiled, frames=1, timing_resolution=None, progress=False)
    ratio = result.methods["bandlimited"].l2 / result.methods["16spp"].l2
    assert ratio <= BARS[name], f"{name}: {ratio:.3f}"
    assert result.methods["bandlimited"].l2 < result.methods["1spp"].l2
