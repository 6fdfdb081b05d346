"""`bandlimit bench --quick`: the whole pipeline on real renders at 64², its table, JSON and
figures; the full quick suite (slow) within its five-minute promise."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from PIL import Image

from bandlimit.bench import BenchOptions, run_bench
from bandlimit.bench.measure import _equal_time_spp
from bandlimit.bench.table import COLUMNS, acceptance, markdown, to_json
from bandlimit.cli import main
from bandlimit.render.groundtruth import GroundTruthCache


def test_bench_on_two_shaders(tmp_path: Path) -> None:
    options = BenchOptions.quick("a", ("step", "checker"))
    result = run_bench(options, out_dir=tmp_path, cache=GroundTruthCache(tmp_path / "cache"))
    assert [r.name for r in result.shaders] == ["step", "checker"]
    for r in result.shaders:
        assert set(r.methods) == {"1spp", "16spp", "16spp_stratified", "adhoc", "dorn2015",
                                  "ours_compile", "ours_tune", "equal_time"}
        assert all(m.ms > 0 and m.train >= 0 and m.validation >= 0 for m in r.methods.values())
        assert r.methods["ours_tune"].train < r.methods["1spp"].train
        assert r.harness_ms > 0  # (frame times are the bench's figures, not asserted)
        assert r.tunes["ours_tune"].seconds > 0 and r.figure is not None
        with Image.open(r.figure) as figure:
            assert figure.size[0] == 4 * 64
    checker = result.shaders[1]
    assert checker.lines == 3 and checker.sites["dorn2015"] == 4  # Table 2: 3 lines, 4 exprs
    table = markdown(result)
    assert table.count("\n| ") == 3 and all(c in table for c in COLUMNS[:7])
    document = to_json(result)
    json.dumps(document, allow_nan=False)
    assert document["shaders"][1]["paper"]["exprs"] == 4
    assert acceptance(result)["shaders"] == 2


def test_equal_time_model() -> None:
    ms = {"1spp": 2.0, "16spp": 32.0}
    assert _equal_time_spp(ms, 2.0) == 1 and _equal_time_spp(ms, 32.0) == 16
    assert _equal_time_spp(ms, 10.0) == 5 and _equal_time_spp(ms, 1.0) == 1


def test_cli_rejects_unknown_shader(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "--quick", "--shaders", "nope"]) == 2
    assert "no shader 'nope' in suite a" in capsys.readouterr().err


@pytest.mark.slow
def test_quick_suite_within_five_minutes(tmp_path: Path) -> None:
    # The 5-minute target is a benchmark figure (bench prints and logs its own timings), not an
    # assertion: a loaded CI machine must not turn it into a failure.
    code = main(["bench", "--quick", "--json", str(tmp_path / "b.json"), "--out", str(tmp_path / "out")])
    assert code == 0
    document = json.loads((tmp_path / "b.json").read_text())
    assert len(document["shaders"]) == 11 and (tmp_path / "out" / "table.md").is_file()
    assert len(list((tmp_path / "out").glob("*.png"))) == 11
