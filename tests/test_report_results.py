"""Result directories: write_results evaluates with the supersampling curve and saves images
and results.json; load_results reads one or a directory of them back; the equal-time point."""

from __future__ import annotations

import dataclasses
import json
import math
import shutil
from pathlib import Path

import pytest
from PIL import Image

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import load_shader
from bandlimit.render.evaluate import EvalResult
from bandlimit.render.groundtruth import GroundTruthCache
from bandlimit.render.scene import SCENE
from bandlimit.report.plot import curve_points, equal_time, error_time_plot
from bandlimit.report.results import (
    CURVE_SPP, OURS, SHOWN, MethodRecord, ShaderResults, load_results, result_directories, write_results,
)
from bandlimit.shaders import builtin_path

RES = 32


def small_results(out: Path, cache: Path, name: str = "checker2") -> EvalResult:
    program = load_shader(builtin_path(name))
    return write_results(emit_program(program, EmitOptions(as_kind="shade")),
                         compile_program(program, CompileOptions(as_shade=True)).glsl, out, name=name,
                         resolution=RES, gt_spp=64, frames=3, timing_resolution=None,
                         cache=GroundTruthCache(cache), progress=False, meta={"written by": "test"})


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, EvalResult]:
    out = tmp_path_factory.mktemp("results") / "checker2"
    return out, small_results(out, tmp_path_factory.mktemp("cache"))


def test_results_json_holds_every_method_and_the_curve(written: tuple[Path, EvalResult]) -> None:
    out, result = written
    data = json.loads((out / "results.json").read_text())
    assert data["shader"] == "checker2" and data["format"] == 1 and data["curve"] == list(CURVE_SPP)
    expected = {"1spp", "16spp", "16spp_stratified", OURS} | {f"{k}spp" for k in CURVE_SPP}
    assert set(data["methods"]) == expected == set(result.methods)
    assert all(len(v) == len(SCENE.train) for v in data["per_view_l2"].values())
    # more samples, less error: the curve falls from 1 to 64 spp
    assert data["methods"]["64spp"]["l2"] < data["methods"]["8spp"]["l2"] < data["methods"]["1spp"]["l2"]
    assert data["methods"][OURS]["l2"] < data["methods"]["16spp"]["l2"]
    assert data["meta"] == {"written by": "test"}



def test_images_are_written_for_the_shown_methods(written: tuple[Path, EvalResult]) -> None:
    out, _ = written
    data = json.loads((out / "results.json").read_text())
    assert set(data["images"]) == set(SHOWN)
    assert set(data["error_images"]) == set(SHOWN) - {"ground_truth"}
    for group in (data["images"], data["error_images"]):
        for paths in group.values():
            assert len(paths) == len(SCENE.train)
            for rel in paths:
                with Image.open(out / rel) as image:
                    assert image.size == (RES, RES) and image.mode == "RGB"
    assert "shade_bl" in (out / "bandlimited.glsl").read_text()
    assert "vec3 shade(vec2 p)" in (out / "original.glsl").read_text()


def test_load_results_reads_back_what_was_measured(written: tuple[Path, EvalResult]) -> None:
    out, result = written
    [loaded] = load_results(out)
    assert loaded.name == "checker2" and loaded.resolution == RES and loaded.gt_spp == 64
    assert loaded.noise_floor == pytest.approx(result.noise_floor)
    for name, m in result.methods.items():
        assert loaded.methods[name].l2 == pytest.approx(m.l2)
        assert loaded.methods[name].ms == pytest.approx(m.ms)
        assert loaded.methods[name].per_view_l2 == pytest.approx(m.per_view_l2)
    assert len(loaded.ground_truth_images) == 5 and loaded.methods["2spp"].images == ()
    assert loaded.candidate_source is not None and "shade_bl" in loaded.candidate_source


def test_a_directory_of_result_directories(written: tuple[Path, EvalResult], tmp_path: Path) -> None:
    out, _ = written
    shutil.copytree(out, tmp_path / "b_copy")
    shutil.copytree(out, tmp_path / "a_copy")
    assert [p.name for p in result_directories(tmp_path)] == ["a_copy", "b_copy"]
    assert len(load_results(tmp_path)) == 2


def test_bad_result_directories_are_diagnostics(written: tuple[Path, EvalResult], tmp_path: Path) -> None:
    with pytest.raises(BandlimitError, match="no such directory"):
        load_results(tmp_path / "missing")
    with pytest.raises(BandlimitError, match="no results.json"):
        load_results(tmp_path)
    broken = tmp_path / "broken"
    shutil.copytree(written[0], broken)
    (broken / "images" / "1spp_view0.png").unlink()
    with pytest.raises(BandlimitError, match="missing image"):
        load_results(broken)
    (broken / "results.json").write_text("{not json")
    with pytest.raises(BandlimitError, match="not a readable result directory"):
        load_results(broken)


def _power_law(results: ShaderResults, ours_ms: float, ours_l2: float) -> ShaderResults:
    """The same directory with synthetic numbers: k spp take k ms and have L2 1/sqrt(k)."""
    methods = {results.curve_method(k): MethodRecord(results.curve_method(k), 1 / math.sqrt(k), None,
                                                     float(k), (), (), ()) for k in CURVE_SPP}
    methods[OURS] = MethodRecord(OURS, ours_l2, None, ours_ms, (), (), ())
    return dataclasses.replace(results, methods=methods)


def test_equal_time_interpolates_the_curve(written: tuple[Path, EvalResult]) -> None:
    [loaded] = load_results(written[0])
    same = equal_time(_power_law(loaded, ours_ms=6.0, ours_l2=0.05))
    assert same is not None
    assert same.spp == pytest.approx(6.0) and same.l2 == pytest.approx(1 / math.sqrt(6.0))
    assert equal_time(_power_law(loaded, ours_ms=0.5, ours_l2=0.05)) is None  # faster than 1 spp
    assert equal_time(_power_law(loaded, ours_ms=100.0, ours_l2=0.05)) is None  # beyond 64 spp
    assert [k for k, _, _ in curve_points(loaded)] == list(CURVE_SPP)


def test_plot_is_a_png(written: tuple[Path, EvalResult]) -> None:
    import io

    [loaded] = load_results(written[0])
    with Image.open(io.BytesIO(error_time_plot(loaded))) as image:
        assert image.format == "PNG" and image.size[0] > 400 and image.size[1] > 300


@pytest.mark.slow
def test_cli_eval_writes_a_result_directory(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "cache"))
    compiled = tmp_path / "c.glsl"
    assert main(["compile", "checker2", "-o", str(compiled)]) == 0
    assert main(["eval", "checker2", str(compiled), "--res", "32", "--gt-spp", "32", "--frames", "1",
                 "--results", str(tmp_path / "r")]) == 0
    [loaded] = load_results(tmp_path / "r")
    assert set(loaded.curve) == set(CURVE_SPP) and OURS in loaded.methods
