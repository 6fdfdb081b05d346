"""The tune pipeline at small sizes: one compile, determinism, interrupts, budget, the log, the
specialized output, the command line."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import bandlimit.rewrite.bandlimit as rewrite
from bandlimit.cli import main
from bandlimit.front.glsl import load_shader
from bandlimit.render.context import gl_context
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import score
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import training_scene
from bandlimit.sources import shade_source
from bandlimit.search.genetic import GeneticOptions
from bandlimit.search.log import tune_log
from bandlimit.search.progress import TuneProgress
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions, TuneResult, tune
from bandlimit.shaders import builtin_path

ROOT = Path(__file__).resolve().parents[1]
# checker2 has 6 sites (64 genomes); 6 x 3 x 2 = 36 proposals keep the GA from enumerating
SMALL_GA = GeneticOptions(population=6, generations=3, restarts=2)
SMALL = TuneOptions(SMALL_GA, SimplexOptions(restarts=2, max_evaluations=25), resolution=48,
                    gt_spp=64)


def _path(name: str) -> Path:
    path = builtin_path(name)
    assert path is not None
    return path


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> GroundTruthCache:
    return GroundTruthCache(tmp_path_factory.mktemp("gt"))


class _CountPrograms:
    def __init__(self, monkeypatch: pytest.MonkeyPatch) -> None:
        ctx = gl_context()
        self.fragments: list[str] = []
        original = ctx.program

        def program(*args: object, **kwargs: object) -> object:
            self.fragments.append(str(kwargs.get("fragment_shader", "")))
            return original(*args, **kwargs)
        monkeypatch.setattr(ctx, "program", program)


class _CountRewrites:
    """Counts calls of the rewrite's entry point, wherever a module imported it from."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch) -> None:
        self.calls = 0
        original = rewrite.band_limit

        def counted(*args: Any, **kwargs: Any) -> Any:
            self.calls += 1
            return original(*args, **kwargs)
        for name, module in list(sys.modules.items()):
            if name.startswith("bandlimit") and getattr(module, "band_limit", None) is original:
                monkeypatch.setattr(module, "band_limit", counted)


def test_one_compile_of_the_search_variant_per_tune(monkeypatch: pytest.MonkeyPatch,
                                                     cache: GroundTruthCache) -> None:
    count = _CountPrograms(monkeypatch)
    rewrites = _CountRewrites(monkeypatch)
    result = tune(load_shader(_path("checker2")), SMALL, cache=cache)
    # the search variant and the specialized output; which coefficients the best genome reads
    # comes from the first (`Result.liveness`), not from a rewrite of its own
    assert rewrites.calls == 2
    assert result.simplex is not None  # Nelder–Mead ran: the live coefficients were asked for
    searched = [f for f in count.fragments if "bl_site_on" in f]
    assert len(searched) == 1
    # the only other program: the original's sampling program (ground truth and baseline)
    assert len(count.fragments) == 2
    assert result.evaluations > 20  # every one of them drawn by that single program
    assert not result.genetic.log.exhaustive and result.genetic.log.generations


def test_same_seed_same_bytes(cache: GroundTruthCache) -> None:
    program = load_shader(_path("checker2"))
    a, b = tune(program, SMALL, cache=cache), tune(program, SMALL, cache=cache)
    assert a.glsl == b.glsl
    assert a.genetic.log.generations == b.genetic.log.generations
    assert a.coefficients == b.coefficients and a.errors == b.errors
    assert "bl_site_on" not in a.glsl and "uniform" not in a.glsl  # specialized


def _check_result(result: TuneResult) -> None:
    e = result.errors
    assert e["tuned"].train <= min(e["none"].train, e["all"].train)
    assert e["tuned"].train <= e["genetic"].train
    assert set(result.coefficients) <= {i for i, on in enumerate(result.genome) if on}
    assert set(result.coefficients) <= result.tunable


def test_log_records_the_search(cache: GroundTruthCache) -> None:
    result = tune(load_shader(_path("circles1")), SMALL, cache=cache)
    _check_result(result)
    log = json.loads(json.dumps(tune_log(result, "circles1")))  # JSON-clean
    assert log["result"]["genome"] == "".join("1" if b else "0" for b in result.genome)
    assert set(log["errors"]) == {"none", "all", "genetic", "tuned", "16spp"}
    for errors in log["errors"].values():
        assert errors["train"] > 0 and errors["validation"] > 0
    assert log["genetic"]["exhaustive"] and len(log["genetic"]["best_genomes"]) == 10
    assert log["simplex"]["restarts_done"] == 2
    assert log["evaluations_per_second"] > 1
    assert set(log["timings"]) >= {"ground_truth", "genetic", "simplex", "validation", "total"}
    assert log["device"] == result.device != ""
    # squares are their exact moments: no width of their own to tune
    assert [s["tunable"] for s in log["sites"]] == [True, False, True, False, True]


def test_specialized_output_scores_what_the_log_says(cache: GroundTruthCache) -> None:
    path = _path("circles1")
    result = tune(load_shader(path), SMALL, cache=cache)
    original = Renderer(shade_source(path), SMALL.resolution)
    specialized = Renderer(result.glsl, SMALL.resolution)  # shade input: shade_bl output
    for which in ("train", "validation"):
        views = training_scene().views(which)  # what tune fits and guards on
        truth = [ground_truth(original, v, SMALL.gt_spp, SMALL.gt_seed, cache=cache) for v in views]
        l2 = score([specialized.render(v) for v in views], truth).l2
        logged = getattr(result.errors["tuned"], which)
        assert l2 == pytest.approx(logged, abs=2e-4)


class _InterruptAfter(TuneProgress):
    def __init__(self, evaluations: int) -> None:
        self.left = evaluations

    def evaluated(self, seconds: float) -> None:
        self.left -= 1
        if self.left == 0:
            raise KeyboardInterrupt


@pytest.mark.parametrize("after", [1, 5, 40])
def test_an_interrupt_keeps_the_best_so_far(after: int, cache: GroundTruthCache) -> None:
    # 1: during the first genome; 5: in the genetic search; 40: in Nelder–Mead
    options = TuneOptions(SMALL_GA, SimplexOptions(restarts=50), resolution=48, gt_spp=64)
    result = tune(load_shader(_path("checker2")), options, cache=cache,
                  progress=_InterruptAfter(after))
    assert result.stopped_early == "interrupted"
    if after == 40:
        assert result.simplex is not None and result.simplex.stopped_early == "interrupted"
    else:
        assert result.simplex is None
    _check_result(result)
    assert "shade_bl" in result.glsl


def test_budget_bounds_the_run(cache: GroundTruthCache) -> None:
    program = load_shader(_path("checker2"))
    tune(program, SMALL, cache=cache)  # ground truth cached: the budget is the search's
    start = time.monotonic()
    result = tune(program, TuneOptions(resolution=48, gt_spp=64, budget_s=2.0), cache=cache)
    # Not a timing bar: the unbudgeted default search runs for minutes, so a budget that is
    # ignored fails here; the margin is for a loaded machine (one evaluation may overrun).
    assert time.monotonic() - start < 2.0 + 10.0
    assert result.stopped_early == "budget"
    _check_result(result)


def test_cli_tune_writes_output_and_log_deterministically(tmp_path: Path,
                                                           monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "cache"))
    args = ["tune", "checker2", "--res", "48", "--gt-spp", "64", "--population", "6",
            "--generations", "3", "--restarts", "2", "--simplex-restarts", "2", "--seed", "4"]
    assert main(args + ["-o", str(tmp_path / "a.glsl")]) == 0
    assert main(args + ["-o", str(tmp_path / "b.glsl"), "--log", str(tmp_path / "b.json")]) == 0
    assert (tmp_path / "a.glsl").read_bytes() == (tmp_path / "b.glsl").read_bytes()
    log = json.loads((tmp_path / "a.tune.json").read_text())
    assert log["options"]["genetic"]["seed"] == log["options"]["simplex"]["seed"] == 4 and (tmp_path / "b.json").exists()


def test_cli_tune_refuses_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "s.glsl"
    shader.write_text("vec3 shade(vec2 p) { return vec3(step(0.5, fract(p.x))); }\n")
    assert main(["tune", str(shader), "-o", str(shader)]) == 2
    assert "refusing to overwrite" in capsys.readouterr().err
    assert shader.read_text().startswith("vec3 shade")
    bad = tmp_path / "bad.glsl"
    bad.write_text("vec3 shade(vec2 p) { return vec3(q); }\n")
    assert main(["tune", str(bad), "-o", str(tmp_path / "o.glsl")]) == 2
    assert "bad.glsl:1:" in capsys.readouterr().err
    assert main(["tune", str(shader), "-o", str(tmp_path / "o.glsl"), "--log",
                 str(tmp_path / "o.glsl")]) == 2
    assert "the log would overwrite the output" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["tune", str(shader), "-o", str(tmp_path / "o.glsl"), "--budget", "0"])
    assert not (tmp_path / "o.glsl").exists()


def test_sigint_writes_the_best_result_so_far(tmp_path: Path) -> None:
    env = {**os.environ, "BANDLIMIT_CACHE": str(tmp_path / "cache"),
           "PYTHONPATH": str(ROOT / "src")}
    out = tmp_path / "c.glsl"
    proc = subprocess.Popen(
        [sys.executable, "-m", "bandlimit.cli", "tune", "circles1", "-o", str(out),
         "--res", "48", "--gt-spp", "64", "--budget", "600", "--simplex-restarts", "100000"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
        # a shell without job control starts background jobs with SIGINT ignored, and Python
        # then raises no KeyboardInterrupt: the child gets the default disposition back
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert proc.stderr is not None
    # a line per stage when stderr is not a terminal; the restarts are far more than the run
    # can finish, so the signal always lands inside Nelder-Mead
    try:
        for line in proc.stderr:
            if line.startswith("nelder-mead"):
                break
        time.sleep(0.2)
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:  # a failing run leaves no tune behind for its 600-s budget
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, stderr
    assert "interrupted: wrote the best result found so far" in stdout
    log = json.loads((tmp_path / "c.tune.json").read_text())
    assert log["stopped_early"] == "interrupted"
    assert log["simplex"]["restarts_done"] < 100000
    assert "shade_bl" in out.read_text() and np.isfinite(log["errors"]["tuned"]["validation"])


def test_a_shader_without_sites_tunes_to_itself(tmp_path: Path, cache: GroundTruthCache) -> None:
    shader = tmp_path / "ramp.glsl"
    shader.write_text("vec3 shade(vec2 p) { return vec3(0.25 * p.x, 0.5, 0.75); }\n")
    result = tune(load_shader(shader), SMALL, cache=cache)
    assert result.genome == () and result.coefficients == {} and result.simplex is None
    assert result.errors["tuned"] == result.errors["none"] == result.errors["all"]
    assert "shade_bl" in result.glsl
