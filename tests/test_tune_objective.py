"""The search's fitness: the search variant drawn with a genome's uniforms, scored against
ground truth (real llvmpipe renders at small sizes)."""

from __future__ import annotations

import numpy as np
import pytest

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.ir.program import Program
from bandlimit.render.metrics import l2_error
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE
from bandlimit.search.objective import Objective, clamped, site_uniforms, view_error
from bandlimit.shaders import builtin_path

RES = 48


def _program(name: str) -> Program:
    path = builtin_path(name)
    assert path is not None
    return load_shader(path)


def _search_variant(name: str) -> str:
    return compile_program(_program(name), CompileOptions(search_variant=True, as_shade=True)).glsl


def test_fast_error_is_the_papers_l2() -> None:
    rng = np.random.default_rng(3)
    image = rng.uniform(-0.3, 1.4, (20, 30, 3)).astype(np.float32)
    truth = rng.uniform(-0.2, 1.2, (20, 30, 4)).astype(np.float32)
    assert view_error(image, clamped(truth)) == pytest.approx(l2_error(image, truth), rel=1e-6)
    assert view_error(truth[..., :3], clamped(truth)) == 0.0


def test_coefficient_slots_are_those_of_sites_with_a_footprint() -> None:
    checker2 = compile_program(_program("checker2"), CompileOptions(search_variant=True, as_shade=True))
    rules = [s.rule for s in checker2.sites]
    assert rules == ["fract", "step", "fract", "step", "product", "product"]
    # products have no footprint of their own: nothing to tune there
    assert checker2.liveness.slots == (0, 1, 2, 3, None, None)
    assert checker2.liveness.tunable == frozenset({0, 1, 2, 3})


def test_live_coefficients_follow_the_genome() -> None:
    """Circles: sites fract, square, fract, square, step. With the squares replaced they are
    their exact moments (no width to tune) and the fracts' own values are dead."""
    live = compile_program(_program("circles1"), CompileOptions(search_variant=True)).liveness
    assert live.coefficients((True,) * 5) == frozenset({4})
    assert live.coefficients((True, False, True, False, True)) == frozenset({0, 2, 4})
    assert live.coefficients((False,) * 5) == frozenset()
    assert live.switches((True,) * 5) == frozenset({1, 3, 4})  # the fracts' bits do not matter


def test_site_uniforms() -> None:
    values = site_uniforms((True, False, True), {2: 0.5})
    assert values["bl_site_on"].tolist() == [1.0, 0.0, 1.0]
    assert values["bl_site_coef"].tolist() == [1.0, 1.0, 0.5]
    assert site_uniforms(())["bl_site_on"].shape == (1,)  # GLSL arrays have an element at least


def test_switched_off_search_variant_draws_the_original() -> None:
    program = _program("circles1")
    original = Renderer(emit_program(program, EmitOptions(as_kind="shade")), RES)
    search = Renderer(_search_variant("circles1"), RES)
    view = SCENE.views("train")[1]
    search.uniforms.update(site_uniforms((False,) * 5))
    off = search.render(view)
    assert np.abs(off - original.render(view)).max() < 1e-5
    search.uniforms.update(site_uniforms((True,) * 5))
    assert np.abs(search.render(view) - off).mean() > 0.05


def test_coefficients_act_only_on_replaced_sites() -> None:
    renderer = Renderer(_search_variant("circles1"), RES)
    views = SCENE.views("train")[:2]
    truth = [renderer.render(v) for v in views]  # any fixed reference will do here
    objective = Objective(renderer, views, truth)
    step_only = (False, False, False, False, True)
    base = objective(step_only)
    assert objective(step_only, {0: 3.0}) == base  # site 0 is off: its coefficient is unused
    assert objective(step_only, {4: 3.0}) != base
    assert objective.evaluations == 3 and objective.per_second > 0


def test_unused_trailing_array_elements_are_cut_to_the_active_size() -> None:
    # checker2 never reads bl_site_coef[4..5] (products), so the driver keeps 4 elements;
    # writing 6 would be refused
    renderer = Renderer(_search_variant("checker2"), RES)
    renderer.uniforms.update(site_uniforms((True,) * 6, {1: 0.5}))
    image = renderer.render(SCENE.views("train")[0])
    assert np.isfinite(image).all()
    renderer.render(SCENE.views("train")[0], Sampling("gaussian", 4, 0))  # the sampled program too
