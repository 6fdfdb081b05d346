"""The static cost model (`render.cost`, `render.spirv`) on shaders counted by hand.

Each expected count is derived in a comment from the SPIR-V that `spirv-opt -O` makes of the
shader (docs/measurement.md, "Static cost", says what counts): `p.x` is one
OpCompositeExtract, `vec3(s)` one OpCompositeConstruct, `a * b + c` one fused Fma, a branch
one OpBranchConditional; loads of the inputs, the result's store, labels, φ and returns are
free.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from bandlimit.cli import main
from bandlimit.render.cost import (
    CostReport,
    ShaderCost,
    cost_program,
    cost_report,
    shader_cost,
    unrolled,
)
from bandlimit.render.spirv import weigh

pytestmark = pytest.mark.skipif(
    not all(shutil.which(t) for t in ("glslangValidator", "spirv-opt", "spirv-dis")),
    reason="the static cost model needs glslang-tools and spirv-tools")

# per sample of the supersampling loop: o.x * dpdx, o.y * dpdy, two adds for the position,
# one add into the sum (the first add to 0 folds away, the final / 16 takes its place)
SAMPLE_OVERHEAD = 5


def test_a_product_is_three_instructions() -> None:
    # extract p.x, multiply, construct the vec3
    assert shader_cost("vec3 shade(vec2 p) { return vec3(p.x * 2.0); }") == ShaderCost(3, 0, 3)


BRANCH = """float shade(vec2 p) {
    float r = p.x;
    if (p.y > 0.0) { r = sin(r) * cos(r) + 2.0; } else { r = r * 3.0; }
    return r;
}"""


def test_the_heaviest_branch_counts() -> None:
    # entry: extract x, extract y, compare, branch (4); then: sin, cos, fma (3); else: mul (1)
    c = shader_cost(BRANCH)
    assert (c.ops, c.transcendentals, c.total) == (4 + 3, 2, 4 + 3 + 1)


def test_a_constant_loop_unrolls_to_its_copies() -> None:
    # extract x, extract y, then five (add, sin): nothing of the loop's own control remains
    loop = """float shade(vec2 p) {
    float s = p.y;
    for (int i = 0; i < K; ++i) { s = sin(s + p.x); }
    return s;
}"""
    for k in (1, 5, 9):
        c = shader_cost(loop.replace("K", str(k)))
        assert (c.ops, c.transcendentals, c.unbounded_loops) == (2 + 2 * k, k, 0)
    assert "[[unroll]] for (" in unrolled(loop)


def test_a_loop_with_a_break_counts_its_trip_count() -> None:
    # spirv-opt does not unroll it; its induction variable gives 8 iterations of: header
    # (compare, branch), the test (convert n, extract y, compare, branch), the sum (extract x,
    # mul, sin, add), the step (iadd): 11 each
    loop = """float shade(vec2 p) {
    float s = 0.5;
    for (int n = 1; n <= 8; ++n) { if (float(n) > p.y) break; s += sin(p.x * float(n)); }
    return s;
}"""
    c = shader_cost(loop)
    assert (c.ops, c.transcendentals, c.unbounded_loops) == (8 * 11, 8, 0)
    assert c.total == 11  # each instruction once


def test_a_dynamic_loop_is_counted_once_and_flagged() -> None:
    c = shader_cost("""float shade(vec2 p) {
    float s = p.x;
    for (int i = 0; i < int(p.y); ++i) { s = sin(s); }
    return s;
}""")
    assert c.unbounded_loops == 1 and c.transcendentals == 1


SPLIT = """float shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    float w = abs(dpdx.x);
    float near = 0.0;
    float far = 0.0;
    if (w <= 0.18) { near = exp(p.x) * w; }
    if (w > 0.18) { far = sin(p.x) * w; }
    return mix(far, near, float(w <= 0.18));
}"""
ONE_BRANCH = """float shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    float w = abs(dpdx.x);
    float r;
    if (w <= 0.18) { r = exp(p.x) * w; } else { r = sin(p.x) * w; }
    return r;
}"""


def test_a_split_helper_counts_both_regimes() -> None:
    # extract dpdx.x, abs, compare, branch (4); near: extract, exp, mul (3); compare, branch
    # (2); far: extract, sin, mul (3); the mix's select and FMix (2)
    split = shader_cost(SPLIT)
    assert (split.ops, split.transcendentals) == (4 + 3 + 2 + 3 + 2, 2)
    # one branch per site: only one regime on any path
    one = shader_cost(ONE_BRANCH)
    assert (one.ops, one.transcendentals, one.total) == (4 + 3, 1, 4 + 3 + 3)


def test_transcendentals_are_counted_and_other_builtins_are_not() -> None:
    shader = ("vec3 shade(vec2 p) { return vec3(exp(p.x) + sin(p.y) * sqrt(p.x) "
              "+ inversesqrt(p.y) + pow(p.x, p.y) + atan(p.x, p.y) + floor(p.x)); }")
    assert shader_cost(shader).transcendentals == 6
    assert shader_cost(shader, 16).transcendentals == 6 * 16


@pytest.mark.parametrize("shader", ["vec3 shade(vec2 p) { return vec3(p.x * 2.0); }", BRANCH])
def test_sixteen_samples_are_sixteen_copies_and_the_loop(shader: str) -> None:
    """Nothing of these depends on anything but p: the loop is exactly 16 copies plus the
    per-sample position and sum."""
    one, sixteen = shader_cost(shader), shader_cost(shader, 16)
    assert sixteen.ops == 16 * one.ops + 16 * SAMPLE_OVERHEAD
    assert sixteen.transcendentals == 16 * one.transcendentals


def test_work_independent_of_p_is_shared_by_the_samples() -> None:
    # sin(u_time) is computed once for all sixteen samples (the loop is counted, not multiplied)
    shader = "uniform float u_time;\nvec3 shade(vec2 p) { return vec3(p.x * sin(u_time)); }"
    one, sixteen = shader_cost(shader), shader_cost(shader, 16)
    assert sixteen.transcendentals == one.transcendentals == 1
    assert sixteen.ops < 16 * one.ops + 16 * SAMPLE_OVERHEAD


def test_the_wrapper_keeps_inputs_unknown_and_the_users_main_out_of_the_way() -> None:
    text = "out vec4 fragColor;\nvoid main() { fragColor = vec4(1.0); }\n" + SPLIT
    program = cost_program(text)
    assert "in vec2 blc_dpdx;" in program and "#define main blc_user_main" in program
    assert shader_cost(text) == shader_cost(SPLIT)


def test_a_solid_texture_and_a_held_input_are_inputs_of_the_counted_shader() -> None:
    # vec3 p.x * 2.0: extract, multiply, construct (as the vec2 case); a held vNormal's z: one
    # more extract and one fma with it
    solid = "vec3 shade(vec3 p) { return vec3(p.x * 2.0); }"
    assert shader_cost(solid) == ShaderCost(3, 0, 3)
    assert "in vec3 blc_dpdx;" in cost_program(solid)
    held = "vec3 shade(vec2 vUv, vec3 vNormal) { return vec3(vUv.x * 2.0 + vNormal.z); }"
    assert "layout(location = 3) in vec3 blc_held0;" in cost_program(held)
    assert shader_cost(held) == ShaderCost(4, 0, 4)
    # the samples move the coordinate only: a vec3 position costs a 3-vector's adds per sample
    sixteen = shader_cost(solid, 16)
    assert sixteen.ops == 16 * 3 + 16 * SAMPLE_OVERHEAD


def test_weigh_reads_a_hand_written_module() -> None:
    """`weigh` alone: two arms of one branch, interface traffic free."""
    text = """OpEntryPoint Fragment %4 "main" %9
OpName %8 "blc_sink"
%9 = OpVariable %10 Input
%4 = OpFunction %2 None %3
%5 = OpLabel
%11 = OpLoad %6 %9
%12 = OpFOrdGreaterThan %13 %11 %14
OpSelectionMerge %20 None
OpBranchConditional %12 %15 %16
%15 = OpLabel
%17 = OpExtInst %6 %1 Exp %11
%18 = OpFMul %6 %17 %17
OpBranch %20
%16 = OpLabel
%19 = OpFAdd %6 %11 %11
OpBranch %20
%20 = OpLabel
%21 = OpPhi %6 %18 %15 %19 %16
%22 = OpAccessChain %23 %8 %24
OpStore %22 %21
OpReturn
OpFunctionEnd
"""
    w = weigh(text, "blc_sink")
    assert (w.ops, w.transcendentals, w.total, w.unbounded_loops) == (4, 1, 5, 0)


def test_the_report_of_a_compiled_builtin() -> None:
    from bandlimit.compiler import CompileOptions, compile_program
    from bandlimit.front.glsl import load_shader
    from bandlimit.shaders import builtin_path
    from bandlimit.sources import shade_source

    path = builtin_path("checker2")
    assert path is not None
    ours = compile_program(load_shader(path), CompileOptions(as_shade=True)).glsl
    report = cost_report(shade_source(path), ours)
    assert isinstance(report, CostReport) and report.ours is not None
    assert report.supersampled.ops == 16 * report.original.ops + 16 * SAMPLE_OVERHEAD
    # two exact pulse trains (value and slope in one call each, issue 15's fused helpers), both
    # regimes counted: far heavier than the original, lighter than 16 samples
    assert report.ours.transcendentals >= 8 and report.ours.ops > 10 * report.original.ops
    assert report.ours.ops < report.supersampled.ops
    assert report.ratio() == pytest.approx(report.ours.ops / report.supersampled.ops)
    record = report.to_json()
    assert set(record) >= {"original", "16spp", "ours", "ours_over_original", "ours_over_16spp"}


def test_cost_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cost", "step", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["original"]["ops"] == 3  # extract p.x, step, construct
    assert record["16spp"]["ops"] == 16 * 3 + 16 * SAMPLE_OVERHEAD
    ratio = record["ours"]["ops"] / record["16spp"]["ops"]
    assert record["ours_over_16spp"] == pytest.approx(ratio)
    assert main(["cost", "step"]) == 0
    assert "16 spp" in capsys.readouterr().out


def test_compile_and_eval_json_carry_the_cost(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    out = f"{tmp_path}/checker2_bl.glsl"
    assert main(["compile", "checker2", "-o", out, "--no-verify", "--json"]) == 0
    cost = json.loads(capsys.readouterr().out)["cost"]
    assert cost["16spp"]["ops"] > cost["ours"]["ops"] > cost["original"]["ops"] > 0  # issue 15
    assert main(["eval", "checker2", out, "--res", "16", "--gt-spp", "16", "--frames", "1",
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["cost"] == cost


def test_a_bench_row_carries_the_cost_ratios() -> None:
    from bandlimit.bench.measure import MethodScore, ShaderResult, TuneSummary
    from bandlimit.bench.table import COLUMNS, row, shader_json

    score = MethodScore(0.1, 0.1, 20.0, 1.0)
    tune = TuneSummary(1.0, 1, (True,), {}, 0.1, 0.1, None)
    methods = ("1spp", "16spp", "16spp_stratified", "adhoc", "dorn2015", "ours_compile",
               "ours_tune", "equal_time")
    cost = {"1spp": ShaderCost(10, 0, 10), "16spp": ShaderCost(240, 0, 240),
            "ours_tune": ShaderCost(60, 2, 60)}
    r = ShaderResult("checker", 3, {"ours": 1}, {m: score for m in methods}, 0.5, 0.01, 1,
                     {"ours_tune": tune, "dorn2015": tune}, 1.0, cost=cost)
    assert r.cost_ratio() == 0.25 and r.cost_ratio("ours_tune", "1spp") == 6.0
    assert r.cost_ratio("adhoc") is None  # not counted: no ratio, not a zero
    cells = dict(zip(COLUMNS, row(r)))
    assert cells["ops ours/orig | ours/16spp"] == "6.00 \\| 0.25"
    record = shader_json(r)
    assert record["cost_ratio"] == {"original": 6.0, "16spp": 0.25}
    assert record["cost"]["ours_tune"]["transcendentals"] == 2


def test_a_corpus_row_carries_the_cost_ratios() -> None:
    from bandlimit.bench.corpus import CorpusRow
    from bandlimit.bench.corpus_table import cost_ratio, row_cells

    methods = ("1spp", "16spp", "verified")
    cost = {"1spp": ShaderCost(10, 0, 10), "16spp": ShaderCost(240, 0, 240),
            "verified": ShaderCost(120, 4, 130)}
    r = CorpusRow("x", "ok", l2={m: 0.1 for m in methods}, noise_floor=0.01, cost=cost)
    assert cost_ratio(r) == 0.5 and cost_ratio(r, "verified", "1spp") == 12.0
    assert "12.00 \\| 0.50" in row_cells(r, methods)
    failed = CorpusRow("y", "crash", "boom")
    assert len(row_cells(failed, methods)) == len(row_cells(r, methods))


def test_missing_tools_are_a_diagnostic(monkeypatch: pytest.MonkeyPatch,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    import bandlimit.render.cost as cost
    from bandlimit.cli.costing import cost_field

    real = shutil.which
    monkeypatch.setattr(cost.shutil, "which", lambda name: None if name == "spirv-opt"
                        else real(name))
    cost.shader_cost.cache_clear()  # counted before: the cache would not run the tools
    assert main(["cost", "step"]) == 2
    assert "spirv-opt not found" in capsys.readouterr().err
    assert "spirv-opt not found" in cost_field("vec3 shade(vec2 p) { return vec3(p.x); }",
                                               None)["error"]
    assert cost.method_costs("vec3 shade(vec2 p) { return vec3(p.y); }", {}, {"1spp": 1}) == {}
