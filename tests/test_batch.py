"""`bandlimit tune DIR -o OUTDIR` (bench/batch.py, bench/pool.py; docs/scale.md): serial, local
workers and Ray give the same outputs, a broken shader fails alone, re-runs skip what is up to
date, and `bench --suite DIR --jobs` measures the same rows."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path
from typing import Any

import pytest

from bandlimit.bench.batch import MANIFEST, tune_directory
from bandlimit.bench.pool import Placement
from bandlimit.cli import main
from bandlimit.search.genetic import GeneticOptions
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions
from bandlimit.shaders import builtin_path

SHADERS = ("checker1", "circles1", "step", "pulse")
TINY = ["--population", "4", "--generations", "2", "--restarts", "0", "--simplex-restarts", "1",
        "--res", "16", "--gt-spp", "16"]
TINY_OPTIONS = TuneOptions(GeneticOptions(population=4, generations=2, restarts=0),
                           SimplexOptions(restarts=1), resolution=16, gt_spp=16)
BROKEN = "float shade(vec2 p) { return sin(p.x) +; }\n"
# The log's fields that measure the run rather than its result (docs/scale.md).
TIMED = ("device", "evaluations_per_second", "timings")


def _library(root: Path, names: tuple[str, ...] = SHADERS) -> Path:
    """A directory of built-in shaders, one in a subdirectory (OUTDIR mirrors it)."""
    for i, name in enumerate(names):
        path = builtin_path(name)
        assert path is not None
        target = root / ("sub" if i == 0 else "") / f"{name}.glsl"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, target)
    return root


def _outputs(out: Path) -> dict[str, bytes]:
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*.glsl"))}


def _result_of(log: Path) -> dict[str, Any]:
    """The log less what depends on the machine's speed."""
    data = json.loads(log.read_text())
    for key in TIMED:
        data.pop(key)
    for part in ("genetic", "simplex"):
        if data[part]:
            data[part].pop("seconds")
    return data


def _tune(src: Path, out: Path, *extra: str) -> int:
    return main(["tune", str(src), "-o", str(out), *TINY, *extra])


def test_serial_and_two_workers_write_identical_outputs(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]
                                                        ) -> None:
    src = _library(tmp_path / "in")
    assert _tune(src, tmp_path / "serial") == 0
    assert _tune(src, tmp_path / "jobs", "--jobs", "2") == 0
    serial, jobs = _outputs(tmp_path / "serial"), _outputs(tmp_path / "jobs")
    assert set(serial) == {"sub/checker1.glsl", "circles1.glsl", "step.glsl", "pulse.glsl"}
    assert serial == jobs
    for name in serial:
        log = Path(name).with_suffix(".tune.json")
        assert _result_of(tmp_path / "serial" / log) == _result_of(tmp_path / "jobs" / log)
    err = capsys.readouterr().err
    assert "in 2 worker processes" in err and "[4/4]" in err


def test_a_broken_shader_fails_alone(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _library(tmp_path / "in", SHADERS[:3])
    (src / "broken.glsl").write_text(BROKEN)
    assert _tune(src, tmp_path / "out", "--jobs", "2") == 2
    captured = capsys.readouterr()
    assert "broken.glsl: FAILED" in captured.err
    assert "3 tuned, 0 up to date, 1 failed of 4" in captured.out
    assert "failed: broken.glsl:" in captured.out
    assert set(_outputs(tmp_path / "out")) == {"sub/checker1.glsl", "circles1.glsl", "step.glsl"}
    manifest = json.loads((tmp_path / "out" / MANIFEST).read_text())
    assert "broken.glsl" not in manifest["shaders"] and len(manifest["shaders"]) == 3
    # still broken on a re-run: tried again (not "up to date"), the rest skipped
    assert _tune(src, tmp_path / "out") == 2
    assert "0 tuned, 3 up to date, 1 failed of 4" in capsys.readouterr().out


def test_a_rerun_skips_what_is_up_to_date(tmp_path: Path) -> None:
    src = _library(tmp_path / "in", SHADERS[:3])
    out = tmp_path / "out"
    events: list[str] = []
    first = tune_directory(src, out, TINY_OPTIONS)
    assert len(first.tuned) == 3 and not first.skipped
    stamps = {p: p.stat().st_mtime_ns for p in out.rglob("*.glsl")}
    again = tune_directory(src, out, TINY_OPTIONS, events=events.append)
    assert again.tuned == () and len(again.skipped) == 3
    assert {p: p.stat().st_mtime_ns for p in out.rglob("*.glsl")} == stamps
    assert "3 up to date, 0 to tune" in events[0]
    # an edited source, a deleted output, an edited output: each re-tuned, the rest skipped
    with (src / "circles1.glsl").open("a") as f:
        f.write("// edited\n")
    (out / "step.tune.json").unlink()
    third = tune_directory(src, out, TINY_OPTIONS)
    assert third.tuned == ("circles1.glsl", "step.glsl") and third.skipped == ("sub/checker1.glsl",)
    (out / "sub" / "checker1.glsl").write_text("// mine now\n")
    assert tune_directory(src, out, TINY_OPTIONS).tuned == ("sub/checker1.glsl",)
    # another option (the seed) is another key: everything again
    seeded = TuneOptions(GeneticOptions(population=4, generations=2, restarts=0, seed=3),
                         SimplexOptions(restarts=1, seed=3), resolution=16, gt_spp=16)
    assert len(tune_directory(src, out, seeded).tuned) == 3


@pytest.mark.parametrize("argv, message", [
    (["--budget", "5"], "without a wall-clock budget"),
    (["--log", "x.json"], "apply to one shader"),
])
def test_a_directory_refuses_what_would_break_it(tmp_path: Path, argv: list[str], message: str,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    src = _library(tmp_path / "in", SHADERS[:1])
    assert _tune(src, tmp_path / "out", *argv) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_batch_flags_are_validated(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _library(tmp_path / "in", SHADERS[:1])
    assert main(["tune", "step", "-o", str(tmp_path / "o.glsl"), "--jobs", "2"]) == 2
    assert "tune a directory" in capsys.readouterr().err
    for bad in (["--jobs", "0"], ["--jobs", "x"], ["--jobs", "2", "--ray", "auto"],
                ["--ray", " "]):
        with pytest.raises(SystemExit) as exit_:
            _tune(src, tmp_path / "out", *bad)
        assert exit_.value.code == 2
    assert _tune(src, src / "out") == 2  # the outputs would be tuned as inputs next time
    assert "inside the shaders' directory" in capsys.readouterr().err
    assert main(["tune", str(src), "-o", "-", *TINY]) == 2
    assert "go to a directory" in capsys.readouterr().err


def test_ray_missing_is_a_diagnostic(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                     capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    src = _library(tmp_path / "in", SHADERS[:1])
    assert _tune(src, tmp_path / "out", "--ray", "auto") == 2
    err = capsys.readouterr().err
    assert "--ray needs Ray" in err and "bandlimit[cluster]" in err


def test_bench_directory_rows_match_with_two_workers(tmp_path: Path) -> None:
    src = _library(tmp_path / "in", SHADERS[:3])
    (src / "broken.glsl").write_text(BROKEN)
    documents = []
    for extra in ([], ["--jobs", "2"]):
        path = tmp_path / f"bench{len(documents)}.json"
        assert main(["bench", "--suite", str(src), "--quick", "--json", str(path), *extra]) == 0
        document = json.loads(path.read_text())
        documents.append([{k: v for k, v in row.items() if k != "seconds"}
                          for row in document["shaders"]])
    assert documents[0] == documents[1]
    assert [row["name"] for row in documents[0]] == ["broken", "circles1", "step", "sub/checker1"]


@pytest.mark.slow
def test_a_local_ray_head_gives_the_serial_results(tmp_path: Path) -> None:
    ray = pytest.importorskip("ray")
    src = _library(tmp_path / "in")
    serial = tune_directory(src, tmp_path / "serial", TINY_OPTIONS)
    root = str(Path(__file__).resolve().parents[1] / "src")
    ray.init(address="local", num_cpus=2, include_dashboard=False, _node_ip_address="127.0.0.1",
             runtime_env={"env_vars": {"PYTHONPATH": root}})  # the workers import this checkout
    try:
        on_ray = tune_directory(src, tmp_path / "ray", TINY_OPTIONS,
                                placement=Placement(ray="auto"))
    finally:
        ray.shutdown()
    assert on_ray.tuned == serial.tuned and len(serial.tuned) == 4 and not on_ray.failed
    assert _outputs(tmp_path / "ray") == _outputs(tmp_path / "serial")


def test_ctrl_c_stops_the_batch_and_records_nothing_partial(tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch
                                                            ) -> None:
    import bandlimit.search.tune as tune_module

    def interrupted(*args: object, **kwargs: object) -> None:
        raise KeyboardInterrupt  # what Ctrl-C does in the middle of the genetic search
    src = _library(tmp_path / "in", SHADERS[:2])
    monkeypatch.setattr(tune_module, "genetic_search", interrupted)
    with pytest.raises(KeyboardInterrupt):
        tune_directory(src, tmp_path / "out", TINY_OPTIONS)
    assert _outputs(tmp_path / "out") == {}  # the best-so-far of a cut search is not a result
    assert json.loads((tmp_path / "out" / MANIFEST).read_text())["shaders"] == {}
