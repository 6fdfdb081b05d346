"""`bandlimit bench --suite corpus|DIR`: per-file rows (a diagnostic is a row), the trivial
filter, markdown and JSON; the whole real-world corpus in `--quick` form (slow, CI)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from bandlimit.bench.corpus import CORPUS_DIR, CorpusOptions, run_corpus, shader_files
from bandlimit.bench.corpus_table import markdown, summary, to_json
from bandlimit.cli import main
from bandlimit.render.groundtruth import GroundTruthCache

STRIPES = """uniform vec2 u_resolution;
void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    gl_FragColor = vec4(vec3(step(0.5, fract(st.x * 3.0))), 1.0);
}
"""
FLAT = "vec3 shade(vec2 p) { return vec3(0.25, 0.5, 0.75); }\n"
BROKEN = "vec3 shade(vec2 p) { return vec3(p.x) + ; }\n"
UNDEFINED = "vec3 shade(vec2 p) { return vec3(log(p.x - 1e6)); }\n"  # NaN everywhere it is seen

# Verified worse than 1.02 x 1 spp in the quick form (32² bench, 32² verification on its own
# views): none since the verification's wide views (2026-12-15; dither_ordered_mod and
# sdf_fragcoord_helper were before). A shader added to this set is a known miss of the
# verification, to be fixed.
KNOWN_WORSE_QUICK: set[str] = set()


def _suite(tmp_path: Path) -> Path:
    directory = tmp_path / "shaders"
    (directory / "sub").mkdir(parents=True)
    (directory / "sub" / "stripes.frag").write_text(STRIPES)
    (directory / "flat.glsl").write_text(FLAT)
    (directory / "broken.glsl").write_text(BROKEN)
    (directory / "undefined.glsl").write_text(UNDEFINED)
    (directory / "notes.txt").write_text("not a shader")
    return directory


def test_rows_statuses_and_filters(tmp_path: Path) -> None:
    directory = _suite(tmp_path)
    result = run_corpus(str(directory), CorpusOptions.quick(tune_s=1.0),
                        cache=GroundTruthCache(tmp_path / "cache"))
    rows = {r.name: r for r in result.rows}
    assert list(rows) == ["broken", "flat", "sub/stripes", "undefined"]
    assert rows["broken"].status == "diagnostic"
    assert "broken" not in summary(result)["worse_than_1spp"]["which"]
    stripes = rows["sub/stripes"]
    assert stripes.status == "ok"
    assert set(stripes.l2) == {"1spp", "16spp", "verified", "unverified", "tuned"}
    assert stripes.l2["1spp"] > stripes.noise_floor and not stripes.trivial  # 3 stripes per unit
    assert stripes.ratio() <= 1.02 and stripes.sites >= 1
    assert rows["flat"].trivial and rows["flat"].l2["1spp"] == 0.0
    assert rows["undefined"].undefined and rows["undefined"].nonfinite["1spp"] > 0
    s = summary(result)
    assert s["counted"] == 1 and s["trivial"] == ["flat"]
    assert list(s["original_nonfinite"]) == ["undefined"]
    assert list(s["failed"]) == ["broken"] and s["worse_than_1spp"]["count"] == 0
    text = markdown(result)
    assert text.count("\n| ") == 5 and "| broken | diagnostic |" in text
    json.dumps(to_json(result), allow_nan=False)


def test_cli_writes_table_and_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    directory = _suite(tmp_path)
    out = tmp_path / "out"
    assert main(["bench", "--suite", str(directory), "--quick", "--no-tune",
                 "--shaders", "stripes,flat", "--out", str(out)]) == 0
    document = json.loads((out / "bench.json").read_text())
    assert [r["name"] for r in document["shaders"]] == ["flat", "sub/stripes"]
    assert "tuned" not in document["shaders"][1]["l2"]
    assert (out / "table.md").read_text() in capsys.readouterr().out + "\n"


def test_cli_rejects_a_missing_directory(tmp_path: Path) -> None:
    assert main(["bench", "--suite", str(tmp_path / "nowhere"), "--quick"]) == 2


@pytest.mark.slow
def test_whole_corpus_quick(tmp_path: Path) -> None:
    """Every file of the corpus, quick form (about 2 minutes on 2 cores)."""
    result = run_corpus("corpus", CorpusOptions.quick())
    assert len(result.rows) == len(shader_files(CORPUS_DIR)) >= 110
    failed = [(r.name, r.error) for r in result.rows if not r.measured]
    assert not failed
    assert not [r.name for r in result.rows if r.nonfinite["verified"]]
    s = summary(result)
    assert set(s["worse_than_1spp"]["which"]) <= KNOWN_WORSE_QUICK
    assert s["counted"] >= 100 and s["median_ratio_1spp"] < 0.8
    assert all(math.isfinite(r.noise_floor) for r in result.rows)
