"""Issue 6's quality acceptance, measured with the evaluation protocol.

Circles (the paper's Listing 3) at the protocol's 256² with 2048-spp ground truth (shared with
`bandlimit eval` through the default cache) and 10 Nelder–Mead restarts instead of 100 (the
same optimum here, a tenth of the time); the compile issue's shaders at 128² / 512 spp.
"""

from __future__ import annotations

import pytest

from bandlimit.front.glsl import load_shader
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions, TuneResult, tune
from bandlimit.shaders import builtin_path

SHADERS = ["step", "ridges", "pulse", "checker1", "checker2", "circles1"]


def _tune(name: str, options: TuneOptions) -> TuneResult:
    path = builtin_path(name)
    assert path is not None
    return tune(load_shader(path), options)


@pytest.fixture(scope="module")
def circles() -> TuneResult:
    return _tune("circles1", TuneOptions(simplex=SimplexOptions(restarts=10)))


@pytest.mark.slow
def test_tuned_circles_beat_16spp_and_all_replaced(circles: TuneResult) -> None:
    e = circles.errors
    for which in ("train", "validation"):
        tuned, all_, spp16 = (getattr(e[k], which) for k in ("tuned", "all", "16spp"))
        assert tuned < 0.2 * spp16, which
        assert tuned <= all_ * (1.0 if which == "train" else 1.02), which
    assert circles.genome[4]  # the step is always replaced


@pytest.mark.slow
def test_tuned_circles_within_six_tenths_of_composed_all_replaced(circles: TuneResult) -> None:
    """Issue 6's bar (tuned ≤ 0.6 × all-replaced) against all-replaced by plain composition —
    every site's own form over its footprint, the paper's all-replaced, here without the variance
    model. With the model on, all-replaced is itself the best genome on circles and lies at the
    ground truth's noise floor (docs/search.md), so 0.6 × of it could not be measured."""
    composed = _tune("circles1", TuneOptions(simplex=SimplexOptions(restarts=0),
                                       rewrite=RewriteOptions(moments=False)))
    for which in ("train", "validation"):
        tuned, all_composed = getattr(circles.errors["tuned"], which), getattr(composed.errors["all"], which)
        assert tuned <= 0.6 * all_composed, which


@pytest.mark.slow
@pytest.mark.parametrize("name", SHADERS)
def test_tuned_never_worse_than_both_baselines(name: str) -> None:
    result = _tune(name, TuneOptions(simplex=SimplexOptions(restarts=4), resolution=128, gt_spp=512))
    e = result.errors
    assert e["tuned"].train <= min(e["none"].train, e["all"].train)
    # held-out views: coefficients fitted to the training views may give back a little
    # there (step: +0.1%, errors of 2e-4, inside the ground truth's noise), never more than 2%
    assert e["tuned"].validation <= 1.02 * min(e["none"].validation, e["all"].validation)
    assert e["tuned"].train < e["16spp"].train and e["tuned"].validation < e["16spp"].validation
