"""Verified output (issue 13, "do no harm by default"): `bandlimit compile` switches off the
sites that make a shader worse, falls back to the original when nothing helps, counts
non-finite pixels, and still works where no OpenGL context can be made. Real llvmpipe renders;
the quality checks use views that verification never renders."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.front.glsl import load_shader, parse_shader
from bandlimit.ir.program import Program
from bandlimit.render.context import gl_context
from bandlimit.render.groundtruth import ground_truth
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import SCENE, Scene, View
from bandlimit.search.genetic import GeneticOptions
from bandlimit.search.objective import Objective, clamped
from bandlimit.search.prune import Score, select, units_of
from bandlimit.search.residue import sampled_options
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions, tune
from bandlimit.search.verify import VerifyOptions, guard_validation, verified_compile
from bandlimit.shaders import builtin_path

ROOT = Path(__file__).resolve().parents[1]

# Shaders made worse than 1 spp by the compiler's defaults. (Issue 13's reduced cases,
# `fract(floor(p.y))` and `fract(clamp(p.y, 0.0, 1.0))`, have exact forms since issue 14's value
# structure; a cell id plus a slight ramp is general, and still smoothed as if the argument swept
# across fract's jumps.)
FLOOR_FRACT = "vec3 shade(vec2 p) { return vec3(fract(floor(p.y) + 0.001 * p.x)); }\n"
CEIL_FRACT = "vec3 shade(vec2 p) { return vec3(fract(ceil(p.y * 2.0) - 0.002 * p.x)); }\n"
DOTS3 = """vec3 shade(vec2 p) {
    vec2 pos = 0.5 - fract(p * 3.0);
    float d = dot(pos, pos);
    return vec3(1.0 - smoothstep(0.05, 0.06, d));
}
"""
# a harmful fract (worse than 1 spp with it at every scale) beside a pulse train (better)
CLAMP_PULSE = ("vec3 shade(vec2 p) { return vec3(0.5 * fract(floor(p.y) + 0.001 * p.x) "
               "+ 0.5 * step(0.5, fract(p.x))); }\n")
# 1 / (a difference that is ±0.5 in the original): band-limited, both fracts tend to their mean
# 0.5 as the footprint grows, the difference to 0, and the quotient to ±Inf or NaN
RECIP = "vec3 shade(vec2 p) { return vec3(0.25 / (fract(p.x) - fract(p.x - 0.5))); }\n"

# views verification never renders: the validation views and other tilts and heights
UNSEEN = SCENE.views("validation") + (View(yaw_deg=63.0, height=6.0, pitch_deg=35.0),
                                      View(yaw_deg=100.0, height=2.5, pitch_deg=55.0),
                                      View(yaw_deg=200.0, height=30.0, pitch_deg=22.5))
UNSEEN_RES, UNSEEN_SPP = 256, 256


def _program(text: str, name: str) -> Program:
    return parse_shader(text, f"{name}.glsl")


def _unseen(program: Program, sites: tuple[int, ...]) -> tuple[float, float, int]:
    """L2 of the original at 1 spp and of the output with `sites` replaced on the unseen views,
    and the output's non-finite pixel count there (raw renders)."""
    original = Renderer(emit_program(program, EmitOptions(as_kind="shade")), UNSEEN_RES)
    output = Renderer(compile_program(program, CompileOptions(sites=sites, as_shade=True)).glsl,
                      UNSEEN_RES)
    l2s: list[list[float]] = [[], []]
    bad = 0
    for view in UNSEEN:
        truth = clamped(ground_truth(original, view, UNSEEN_SPP))
        for k, renderer in enumerate((original, output)):
            image = renderer.render(view)
            if k == 1:
                bad += int(np.count_nonzero(~np.isfinite(image).all(axis=-1)))
            d = np.clip(np.nan_to_num(image), 0.0, 1.0) - truth
            l2s[k].append(float(np.mean(np.sqrt((d * d).sum(axis=-1)))))
    return float(np.mean(l2s[0])), float(np.mean(l2s[1])), bad


def _kept(result: object) -> tuple[int, ...]:
    return tuple(s.index for s in result.sites if s.kept)  # type: ignore[attr-defined]


# (dots3 was a third: since the distance rules, `dot(pos, pos)` of a fract polynomial has its
# moments, and its unverified output is no longer worse: 0.052 against 1 spp's 0.38 unseen.)
@pytest.mark.parametrize("name, text", [("floor_fract", FLOOR_FRACT), ("ceil_fract", CEIL_FRACT)])
def test_shaders_the_compiler_makes_worse_are_not_worse_on_unseen_views(name: str, text: str) -> None:
    program = _program(text, name)
    every = tuple(s.index for s in compile_program(program).sites)
    one_spp, compiled, _ = _unseen(program, every)
    assert compiled > 1.05 * one_spp + 1e-3  # the unverified output really is worse
    verified = verified_compile(program)
    one_spp, output, bad = _unseen(program, _kept(verified))
    assert output <= 1.02 * one_spp and bad == 0
    assert verified.verdict is not None and verified.verdict.output.l2 < verified.verdict.compiled.l2
    dropped = [s for s in verified.sites if s.chosen and not s.kept]
    assert dropped and all(s.reason.startswith("dropped") for s in dropped)


def test_falling_back_gives_the_original_with_the_same_interface() -> None:
    program = _program(FLOOR_FRACT, "floor_fract")
    verified = verified_compile(program)
    assert verified.verdict is not None and verified.verdict.fell_back
    assert verified.glsl == compile_program(program, CompileOptions(sites=())).glsl
    assert "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)" in verified.glsl
    assert any("wrote the original" in w for w in verified.warnings)
    assert "0 replaced" in verified.report and "dropped" in verified.report


@pytest.mark.parametrize("name", ["checker2", "circles1"])
def test_a_shader_the_compiler_is_good_at_keeps_its_sites_and_quality(name: str) -> None:
    path = builtin_path(name)
    assert path is not None
    program = load_shader(path)
    verified = verified_compile(program)
    assert verified.verdict is not None and not verified.warnings
    assert all(s.kept for s in verified.sites)
    assert verified.glsl == compile_program(program).glsl  # byte-identical to the unverified
    one_spp, output, _ = _unseen(program, _kept(verified))
    assert output < 0.2 * one_spp


def test_non_finite_pixels_make_a_candidate_unacceptable() -> None:
    program = _program(RECIP, "recip")
    verified = verified_compile(program)
    d = verified.verdict
    assert d is not None and d.original.nonfinite == 0
    assert d.compiled.nonfinite > 0  # counted in the raw render: the metric's clamp hides Inf
    assert d.output.nonfinite == 0 and _kept(verified) == ()
    assert any("non-finite" in s.reason for s in verified.sites)
    assert "non-finite" in verified.warnings[0]


def test_without_a_gl_context_the_output_is_unverified_with_a_warning() -> None:
    def no_context() -> None:
        raise BandlimitError([Diagnostic("cannot create an OpenGL 3.3 context: no EGL display",
                                         path="<render>")])
    program = _program(DOTS3, "dots3")
    verified = verified_compile(program, context=no_context)  # type: ignore[arg-type]
    assert verified.verdict is None and verified.glsl == compile_program(program).glsl
    assert "no EGL display" in verified.skipped and "unverified" in verified.warnings[0]
    assert all(s.kept and s.reason == "not verified" for s in verified.sites)


def test_the_cli_without_egl_writes_the_unverified_output_and_exits_0(tmp_path: Path) -> None:
    """A real failure: glvnd pointed at a vendor file that does not exist finds no EGL device."""
    shader = tmp_path / "dots3.glsl"
    shader.write_text(DOTS3)
    out = tmp_path / "out.glsl"
    env = {**os.environ, "__EGL_VENDOR_LIBRARY_FILENAMES": str(tmp_path / "none.json"),
           "PYTHONPATH": str(ROOT / "src")}
    run = subprocess.run([sys.executable, "-m", "bandlimit.cli", "compile", str(shader), "-o", str(out)],
                         check=False, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert "Traceback" not in run.stderr and "warning: cannot verify" in run.stderr
    assert "not verified" in run.stdout
    assert out.read_text() == compile_program(load_shader(shader)).glsl  # as --no-verify


def test_compile_json_reports_sites_decisions_l2s_and_timings(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "clamp_pulse.glsl"
    shader.write_text(CLAMP_PULSE)
    out = tmp_path / "out.glsl"
    assert main(["compile", str(shader), "-o", str(out), "--json"]) == 0
    captured = capsys.readouterr()
    doc = json.loads(captured.out)  # stdout is one JSON document and nothing else
    assert doc["verified"] is True and doc["skipped"] is None and doc["output"] == str(out)
    assert {"original_1spp", "compiled", "output"} <= set(doc["l2"])
    assert doc["l2"]["output"]["l2"] < doc["l2"]["compiled"]["l2"]
    assert doc["l2"]["output"]["nonfinite"] == 0 and doc["renders"] >= 3
    assert {"gl", "ground_truth", "search", "verify", "total"} <= set(doc["timings_s"])
    assert doc["settings"]["resolution"] == VerifyOptions().resolution
    assert len(doc["settings"]["views"]) + len(doc["settings"]["wide_views"]) == len(
        VerifyOptions().all_views)
    sites = {s["index"]: s for s in doc["sites"]}
    fract = sites[1]
    assert (fract["rule"], fract["kept"]) == ("fract", False)
    assert fract["with"]["l2"] > fract["without"]["l2"] and fract["reason"].startswith("dropped: ")
    assert {2, 3} <= set(doc["replaced"]) and 1 not in doc["replaced"]
    assert "bl_pulsetrain" in out.read_text()


def test_no_verify_gives_the_unverified_output_byte_for_byte(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "clamp_pulse.glsl"
    shader.write_text(CLAMP_PULSE)
    plain, verified = tmp_path / "plain.glsl", tmp_path / "verified.glsl"
    assert main(["compile", str(shader), "-o", str(plain), "--no-verify"]) == 0
    text = capsys.readouterr().out
    assert "verified" not in text and "4 candidate sites, 4 replaced" in text
    assert plain.read_text() == compile_program(load_shader(shader)).glsl
    assert main(["compile", str(shader), "-o", str(verified)]) == 0
    assert verified.read_text() != plain.read_text()  # verification dropped the harmful fract


def test_selection_drops_a_harmful_site_and_keeps_the_rest() -> None:
    """The selection on a made-up additive error: site 2 costs 0.3, every other one saves 0.1."""
    units = units_of([0, 1, 2, 3], 24)

    def measure(on: frozenset[tuple[int, ...]]) -> Score:
        sites = {i for u in on for i in u}
        return Score(1.0 - 0.1 * len(sites - {2}) + (0.3 if 2 in sites else 0.0), 0)
    chosen = select(units, measure, lambda s: True, 1.0)
    assert chosen.kept == frozenset({(0,), (1,), (3,)}) and chosen.score.l2 == pytest.approx(0.7)
    assert chosen.admissible and chosen.sets_scored == 1 + 4  # the whole set, leave-one-out


def test_selection_finds_a_pair_that_only_fails_together() -> None:
    """Sites 0 and 1 make NaN only together (the issue's pnoise): no single removal cures it,
    forward selection does; and many sites are tested in a bounded number of groups."""
    def measure(on: frozenset[tuple[int, ...]]) -> Score:
        sites = {i for u in on for i in u}
        return Score(1.0 - 0.1 * len(sites), 100 if {0, 1} <= sites else 0)
    chosen = select(units_of(range(4), 24), measure, lambda s: True, 1.0)
    kept = {i for u in chosen.kept for i in u}
    assert chosen.admissible and not {0, 1} <= kept and {2, 3} <= kept
    assert units_of(range(100), 24) == tuple(tuple(range(a, b)) for a, b in zip(
        [0, 5, 10, 15] + list(range(20, 97, 4)), [5, 10, 15, 20] + list(range(24, 101, 4))))
    assert chosen.sets_scored <= 2 + 4 * 4


def test_one_gl_compile_of_the_search_variant(monkeypatch: pytest.MonkeyPatch) -> None:
    ctx = gl_context()
    fragments: list[str] = []
    make = ctx.program

    def program(*args: object, **kwargs: object) -> object:
        fragments.append(str(kwargs.get("fragment_shader", "")))
        return make(*args, **kwargs)
    monkeypatch.setattr(ctx, "program", program)
    path = builtin_path("circles2")
    assert path is not None
    program = load_shader(path)
    verified = verified_compile(program)
    assert verified.verdict is not None and verified.verdict.renders > 10
    # one per pass: circles2's Voronoi minimum is a residue, so the sampled pass runs too
    assert sampled_options(program, CompileOptions()) is not None
    assert sum("bl_site_on" in f for f in fragments) == 2
    fragments.clear()
    verified_compile(program, verify=VerifyOptions(sampled_pass=False))
    assert sum("bl_site_on" in f for f in fragments) == 1


def test_the_tune_guard_falls_back_on_worse_or_non_finite_validation_renders() -> None:
    for text, name in ((FLOOR_FRACT, "floor_fract"), (RECIP, "recip")):
        program = _program(text, name)
        search = compile_program(program, CompileOptions(search_variant=True, as_shade=True))
        original = Renderer(emit_program(program, EmitOptions(as_kind="shade")), 64)
        views = SCENE.views("validation")[:2]
        objective = Objective(Renderer(search.glsl, 64), views,
                              [ground_truth(original, v, 64) for v in views])
        n = len(search.sites)
        worse = guard_validation(objective, (True,) * n, {})
        assert worse.fall_back and "wrote the original" in worse.warnings[0]
        assert not guard_validation(objective, (False,) * n, {}).fall_back


def test_tune_never_returns_a_shader_worse_than_the_original_on_its_validation_views() -> None:
    """One fract site: of a linear argument where the training views look (+x, it helps), of a
    piecewise constant one where the validation views look (-x, it turns 0 into 0.5). The
    search picks it on the training views; the guard must give the original back."""
    half = parse_shader("vec3 shade(vec2 p) {\n    float s = p.y * 4.0;\n"
                        "    if (p.x < 0.0) { s = floor(p.y); }\n    return vec3(fract(s));\n}\n",
                        "half.glsl")
    scene = Scene(train=(View(yaw_deg=0.0, height=16.0), View(yaw_deg=25.0, height=16.0)),
                  validation=(View(yaw_deg=180.0, height=16.0), View(yaw_deg=205.0, height=16.0)))
    small = TuneOptions(GeneticOptions(population=8, generations=3, restarts=1),
                        SimplexOptions(restarts=0), resolution=48, gt_spp=32)
    result = tune(half, small, scene=scene)
    tuned = result.errors["tuned"]
    assert tuned.train < 0.5 * result.errors["none"].train  # the search did pick the site
    assert tuned.validation > result.errors["none"].validation + 0.1
    assert not any(result.genome) and "wrote the original" in result.warnings[0]
    assert result.glsl == compile_program(half, CompileOptions(sites=())).glsl


def test_selection_keeps_every_view_safe() -> None:
    """Site 0 lowers the mean but doubles view 1's error: `safe` keeps it out."""
    def measure(on: frozenset[tuple[int, ...]]) -> Score:
        sites = {i for u in on for i in u}
        views = (0.5 - 0.4 * (0 in sites) - 0.1 * (1 in sites), 0.1 + 0.1 * (0 in sites))
        return Score(sum(views) / 2, 0, views)
    original = measure(frozenset())
    chosen = select(units_of(range(2), 24), measure,
                    lambda s: all(v <= o for v, o in zip(s.per_view, original.per_view)), original.l2)
    assert chosen.admissible and chosen.kept == frozenset({(1,)})


def _l2_at_time(program: Program, sites: tuple[int, ...], t: float) -> tuple[float, float]:
    """L2 of the original at 1 spp and of the output with `sites` on three scene views at 64²
    with iTime = `t` (a time verification never draws at)."""
    uniforms = {"iTime": t}
    original = Renderer(emit_program(program, EmitOptions(as_kind="shade")), 64, uniforms=uniforms)
    output = Renderer(compile_program(program, CompileOptions(sites=sites, as_shade=True)).glsl,
                      64, uniforms=uniforms)
    l2s: list[list[float]] = [[], []]
    for view in SCENE.views("validation")[:3]:
        truth = clamped(ground_truth(original, view, 256))
        for k, renderer in enumerate((original, output)):
            d = np.clip(np.nan_to_num(renderer.render(view)), 0.0, 1.0) - truth
            l2s[k].append(float(np.mean(np.sqrt((d * d).sum(axis=-1)))))
    return float(np.mean(l2s[0])), float(np.mean(l2s[1]))


def test_an_animated_shader_is_verified_at_several_times() -> None:
    # fuzz seed 788: harmless while iTime is 0, far worse than 1 spp at iTime 1.3
    program = load_shader(ROOT / "tests/corpus/fuzz/seed788_worse_time.glsl")
    options = VerifyOptions()
    times = options.view_times()
    assert len(times) == len(options.all_views) and len(set(times)) > len(options.views)
    at_zero = verified_compile(program, verify=VerifyOptions(times=(0.0,), wide_times=(0.0,)))
    one_spp, output = _l2_at_time(program, _kept(at_zero), 1.3)
    assert output > 2.0 * one_spp + 1e-2  # verified at t = 0 only, it really is worse later
    verified = verified_compile(program)
    one_spp, output = _l2_at_time(program, _kept(verified), 1.3)
    assert output <= 1.02 * one_spp + 1e-3
    json_times = verified.to_json()["settings"]["times"]  # type: ignore[index]
    assert json_times == list(times)


def test_a_site_kept_by_its_unit_but_under_a_dropped_select_says_why() -> None:
    """The selection kept the unit, but the emitted set leaves the site out (it sits only under
    the condition of a select the set drops: `rewrite.sites.past_hard_selects`)."""
    from bandlimit.search.prune import Comparison
    from bandlimit.search.verdict import _reason
    d = Comparison(True, Score(0.1, 0), Score(0.2, 0), "forward")
    assert _reason(d, False, False).startswith("dropped: it reaches the output only through")
    assert _reason(d, True, False) == "kept: lower error with it"
    assert _reason(d, False, True) == "dropped: the output is the original"
