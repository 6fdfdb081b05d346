"""The evaluation protocol end to end on the paper's checkerboard (Listing 2), and the CLI."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from bandlimit.cli import main
from bandlimit.render.evaluate import EvalResult, evaluate
from bandlimit.render.groundtruth import GroundTruthCache
from bandlimit.report.results import measurement_record
from bandlimit.shaders import builtin_path

CHECKER_PATH = builtin_path("checker2")
assert CHECKER_PATH is not None
CHECKER = CHECKER_PATH.read_text()
# The same checkerboard as a "compiled" candidate: shade_bl ignoring its footprint (= 1 spp).
CANDIDATE = CHECKER.replace("vec3 shade(vec2 p)", "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)")


@pytest.fixture(scope="module")
def small(tmp_path_factory: pytest.TempPathFactory) -> EvalResult:
    cache = GroundTruthCache(tmp_path_factory.mktemp("gt"))
    return evaluate(CHECKER, CANDIDATE, resolution=128, gt_spp=256, cache=cache, progress=False)


def _check_ordering(result: EvalResult) -> None:
    m = result.methods
    assert m["1spp"].l2 > m["16spp"].l2 > m["16spp_stratified"].l2 > result.noise_floor > 0
    assert m["1spp"].psnr < m["16spp"].psnr < m["16spp_stratified"].psnr


def test_checkerboard_errors_order_1spp_16spp_stratified_noise_floor(small: EvalResult) -> None:
    _check_ordering(small)
    assert len(small.view_keys) == 5 and small.views == "train"
    for m in small.methods.values():
        assert len(m.per_view_l2) == 5 and m.l2 == pytest.approx(float(np.mean(m.per_view_l2)))


def test_candidate_is_scored_and_timed_beside_the_baselines(small: EvalResult) -> None:
    m = small.methods
    assert set(m) == {"1spp", "16spp", "16spp_stratified", "bandlimited"}
    assert m["bandlimited"].l2 == pytest.approx(m["1spp"].l2, abs=1e-6)  # same pixels as 1 spp
    assert all(x.ms > 0 for x in m.values())
    assert small.time_ratio("16spp", "1spp") > 2.0  # 16 shader calls per pixel cost more than 1


def test_json_has_the_documented_shape(small: EvalResult) -> None:
    obj = json.loads(json.dumps(measurement_record(small, "checker2")))
    assert {"device", "resolution", "gt_spp", "noise_floor", "methods", "per_view_l2"} <= set(obj)
    assert obj["resolution"] == 128 and obj["gt_spp"] == 256 and obj["shader"] == "checker2"
    assert obj["timing_resolution"] == small.timing_resolution == 1024
    for method in obj["methods"].values():
        assert set(method) == {"l2", "psnr", "ms"}


def test_baseline_seed_must_differ_from_the_ground_truths() -> None:
    with pytest.raises(ValueError, match="seed"):
        evaluate(CHECKER, seed=2, gt_seed=1, progress=False)


def test_cli_render_writes_a_png_and_refuses_bad_input(tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "gt.png"
    assert main(["render", "checker2", "--spp", "16", "--res", "48", "--view", "6", "-o", str(out)]) == 0
    assert Image.open(out).size == (48, 48)
    assert any((tmp_path / "cache").iterdir())  # Gaussian renders go through the cache
    assert main(["render", "checker2", "--view", "10", "-o", str(tmp_path / "x.png")]) == 2
    assert "--view" in capsys.readouterr().err
    shader = tmp_path / "s.glsl"
    shader.write_text(CHECKER)
    assert main(["render", str(shader), "-o", str(shader)]) == 2  # never over an input
    assert shader.read_text() == CHECKER
    compiled = tmp_path / "c.glsl"
    compiled.write_text(CANDIDATE)
    assert main(["render", str(compiled), "--res", "16", "-o", str(tmp_path / "c.png")]) == 0


def test_cli_eval_json_prints_one_object(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "cache"))
    compiled = tmp_path / "c.glsl"
    compiled.write_text(CANDIDATE)
    code = main(["eval", "checker2", str(compiled), "--res", "32", "--gt-spp", "64", "--json",
                 "--images", str(tmp_path / "img")])
    assert code == 0
    obj = json.loads(capsys.readouterr().out)
    assert set(obj["methods"]) == {"1spp", "16spp", "16spp_stratified", "bandlimited"}
    assert (tmp_path / "img" / "bandlimited_error_view4.png").exists()
    assert main(["eval", "checker2", str(CHECKER_PATH), "--res", "16"]) == 2  # not compiled
    assert "shade_bl" in capsys.readouterr().err


def test_cli_passes_uniforms_and_textures(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "t.glsl"
    shader.write_text("uniform sampler2D tex;\nuniform vec3 tint;\nuniform int k;\n"
                      "vec3 shade(vec2 p) { return texture(tex, vec2(0.5)).rgb * tint * float(k); }\n")
    image = tmp_path / "grey.png"
    Image.new("RGBA", (4, 4), (128, 128, 128, 255)).save(image)
    out = tmp_path / "o.png"
    args = ["render", str(shader), "--res", "8", "-o", str(out), "--texture", f"tex={image}",
            "--uniform", "tint=1,0.5,0", "--uniform", "k=2"]
    assert main(args) == 0
    assert tuple(np.asarray(Image.open(out))[0, 0]) == (255, 128, 0)  # 128/255·(2, 1, 0), clamped
    assert main(args[:6]) == 2  # no texture for the sampler
    assert "no texture was given" in capsys.readouterr().err
    assert main(args + ["--uniform", "k=a"]) == 2


@pytest.mark.slow
def test_full_protocol_on_the_checkerboard(tmp_path: Path) -> None:
    cache = GroundTruthCache(tmp_path)
    start = time.perf_counter()
    result = evaluate(CHECKER, cache=cache, progress=False)
    elapsed = time.perf_counter() - start
    _check_ordering(result)
    assert result.resolution == 256 and result.gt_spp == 2048 and cache.misses == 10
    assert math.isfinite(result.noise_floor)
    print(f"ground truth and evaluation: {elapsed:.1f} s")  # the 15-s target is measured, not asserted
