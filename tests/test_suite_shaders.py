"""The built-in suites: every shader lowers, compiles under the bench's three configurations,
validates, renders finite on the plane, and matches the paper's line counts where it should."""

from __future__ import annotations

import numpy as np
import pytest

from bandlimit.bench.configs import CONFIGS
from bandlimit.bench.measure import source_lines
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import SCENE
from bandlimit.shaders import SUITE_A, SUITE_B, builtin_names, builtin_path, suite
from bandlimit.textures import textures_for


def test_suites_and_alias() -> None:
    assert len(SUITE_A) == 11 and len(SUITE_B) == 7
    assert suite("all") == SUITE_A + SUITE_B
    assert builtin_path("checker") == builtin_path("checker2")
    assert builtin_path("zigzag") is not None and builtin_path("zigzag").parent.name == "suite_b"  # type: ignore[union-attr]
    assert set(SUITE_A + SUITE_B) <= set(builtin_names())
    with pytest.raises(KeyError):
        suite("c")


@pytest.mark.parametrize("name", SUITE_A + SUITE_B)
def test_compiles_and_renders_finite(name: str) -> None:
    path = builtin_path(name)
    assert path is not None
    program = load_shader(path)
    textures = textures_for(name)
    view = SCENE.views("train")[0]
    for config, rewrite in CONFIGS.items():
        result = compile_program(program, CompileOptions(rewrite=rewrite, as_shade=True))
        image = Renderer(result.glsl, 24, textures=textures).render(view)
        assert np.all(np.isfinite(image)), (name, config)
        if config != "dorn2015":  # the paper's method with every site on may leave the range
            assert image.min() > -0.05 and image.max() < 1.6, (name, config)


def test_line_counts_follow_table2() -> None:
    counts = {n: source_lines(builtin_path(n).read_text()) for n in SUITE_A}  # type: ignore[union-attr]
    assert [counts[n] for n in ("step", "ridges", "pulse", "checker", "circles1")] == [1, 1, 2, 3, 3]
    assert counts["noise1"] < counts["noise2"] and counts["perlin"] > 50
    assert source_lines("/* a\n b */ float x; // c\n\n  // d\nfloat y;") == 2


def test_site_kinds_of_the_suite() -> None:
    def kinds(name: str) -> set[str]:
        program = load_shader(builtin_path(name))  # type: ignore[arg-type]
        return {s.rule for s in compile_program(program).sites}

    assert kinds("noise1") == {"gabor"}
    assert {"noise", "fract", "smoothstep"} <= kinds("wood")
    assert {"gabor", "texture", "step"} <= kinds("brick")
    assert kinds("perlin") >= {"noise"} and "floor" not in kinds("perlin")
    assert kinds("circles2") == {"select", "length"}  # length(q − centre): a distance site
