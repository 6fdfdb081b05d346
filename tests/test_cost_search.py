"""The error–cost search (issue 15, item 4): per-site choices, the static-cost estimate, the
bound checked on the real count, the Pareto front, and the bench's cheapest-near-best column.
The tunes render on llvmpipe at 16² with 32-spp ground truths (seconds each)."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest

from bandlimit.bench.measure import MethodScore, ShaderResult
from bandlimit.bench.table import cheapest_near_best
from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.render.cost import ShaderCost, shader_cost
from bandlimit.report.plot import pareto_data, pareto_plot
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.search.budget import (
    INFEASIBLE,
    BudgetedFitness,
    CostBound,
    CostModel,
    choice_counts,
    choose_within,
    non_dominated,
    site_alternatives,
)
from bandlimit.search.genetic import GeneticOptions, genetic_search, genome_text
from bandlimit.search.log import tune_log, write_log
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions, TuneResult, tune

# a fract site (with the fract variants as alternatives) and a step site
TINY = ("vec3 shade(vec2 p) {\n    float a = fract(p.x * 3.0);\n"
        "    float b = step(0.3, p.y);\n    return vec3(0.6 * a + 0.4 * b);\n}\n")


def _program():  # type: ignore[no-untyped-def]
    return parse_shader(TINY, "tiny.glsl")


def _options(bound: CostBound) -> TuneOptions:
    return TuneOptions(GeneticOptions(population=6, generations=2, restarts=1),
                       SimplexOptions(restarts=1), budget_s=60, resolution=16, gt_spp=32,
                       cost=bound)


def _model(program, count=None) -> CostModel:  # type: ignore[no-untyped-def]
    from bandlimit.back.glsl import EmitOptions, emit_program

    search = compile_program(program, CompileOptions(search_variant=True, as_shade=True))
    alternatives = site_alternatives(search, RewriteOptions())
    original = emit_program(program, EmitOptions(as_kind="shade"))
    if count is None:
        return CostModel.of(program, original, RewriteOptions(), alternatives)
    return CostModel.of(program, original, RewriteOptions(), alternatives, count=count)


def test_genes_with_choices_enumerate_the_product_and_ties_go_to_the_cheaper() -> None:
    seen: list[tuple[int, ...]] = []

    def fitness(g: tuple[int, ...]) -> float:
        seen.append(g)
        return 0.5 if g[0] == 0 else 0.1  # any form of site 0 is as good as another

    cost = {0: 0.0, 1: 10.0, 2: 3.0, 3: 7.0}
    result = genetic_search(2, fitness, GeneticOptions(), choices=(4, 2),
                            cost=lambda g: cost[g[0]] + 5.0 * g[1])
    assert result.log.exhaustive and len(result.cache) == 8 and len(set(seen)) == 8
    assert result.best == (2, 0)  # the cheapest of the tied best: form 2, site 1 off
    assert genome_text(result.best) == "20"


def test_plain_bits_are_unchanged_by_the_choice_machinery() -> None:
    def fitness(g: tuple[int, ...]) -> float:
        return float(sum(i * (1 if b else -1) for i, b in enumerate(g)))
    a = genetic_search(25, fitness, GeneticOptions(population=8, generations=3, restarts=1))
    b = genetic_search(25, fitness, GeneticOptions(population=8, generations=3, restarts=1),
                       choices=(2,) * 25)
    assert a.best == b.best and all(isinstance(x, bool) for x in a.best)
    assert list(a.cache) == list(b.cache)
    c = genetic_search(25, fitness, GeneticOptions(population=8, generations=3, restarts=1),
                       choices=(3,) * 25)
    assert any(g >= 2 for genome in c.cache for g in genome)  # the third value is explored


def test_non_dominated_front() -> None:
    rng = random.Random(7)
    points = [(k, rng.random(), float(rng.randrange(40))) for k in range(200)]
    front = non_dominated(points)
    assert front and [c for _, _, c in front] == sorted(c for _, _, c in front)
    for _, e, c in front:  # nothing dominates a front point
        assert not any(e2 <= e and c2 <= c and (e2 < e or c2 < c) for _, e2, c2 in points)
    # within the tolerance a costlier point is no better: 0.1% lower error does not count
    assert [k for k, _, _ in non_dominated([("a", 1.0, 1.0), ("b", 0.9995, 2.0)], 1e-3)] == ["a"]
    assert len(non_dominated([("a", 1.0, 1.0), ("b", 0.9995, 2.0)])) == 2
    keys = {k for k, _, _ in front}
    for k, e, c in points:  # every other point is dominated (or equals) a front point
        if k not in keys:
            assert any(e2 <= e and c2 <= c for _, e2, c2 in front)


def test_alternatives_compile_to_the_variant_helpers() -> None:
    program = _program()
    search = compile_program(program, CompileOptions(search_variant=True, as_shade=True))
    alternatives = site_alternatives(search, RewriteOptions())
    rules = [s.rule for s in search.sites]
    assert alternatives[rules.index("fract")] == ("box", "tent", "fourier", "cheap")
    assert alternatives[rules.index("step")] == ("cheap",)
    assert choice_counts(alternatives) == tuple(6 if r == "fract" else 3 for r in rules)
    model = _model(program)
    genome = tuple(2 if r == "fract" else 0 for r in rules)  # fract as its box variant
    text = compile_program(program, model.compile_options(genome)).glsl
    assert "bl_fract_box(" in text and "bl_fract(" not in text
    assert model.real(genome) == shader_cost(text).ops
    # each alternative alone was counted for real when the model was made: its estimate is exact
    assert model.counted >= 1 + 4 and model.estimate(genome) == model.real(genome)
    fourier = tuple(4 if r == "fract" else 0 for r in rules)
    assert model.estimate(fourier) == model.real(fourier) > 10 * model.real(genome)


def test_a_genome_over_the_bound_is_never_rendered_nor_returned() -> None:
    program = _program()
    rules = [s.rule for s in compile_program(program, CompileOptions(as_shade=True)).sites]
    step_on = tuple(1 if r == "step" else 0 for r in rules)
    fract_on = tuple(1 if r == "fract" else 0 for r in rules)
    both = tuple(1 for _ in rules)
    # a counter under which any output replacing the step site breaks the bound
    model = _model(program, count=lambda text: 1000 if "band-limited step" in text else 20)
    rendered: list[tuple[int, ...]] = []
    fit = BudgetedFitness(lambda g: rendered.append(g) or 0.1, model, 100.0)
    assert fit(step_on) >= INFEASIBLE and not rendered
    assert fit(fract_on) == 0.1 and rendered == [fract_on]
    # a counter the estimate cannot foresee: each helper is cheap alone, the two together not
    model = _model(program, count=lambda text: 1000 if "band-limited step" in text and "band-limited fract" in text
                   else 20)
    assert model.estimate(step_on) <= 100 and model.estimate(fract_on) <= 100
    assert model.estimate(both) <= 100  # wrong: both helpers are priced, as cheap
    choice = choose_within({both: 0.01, fract_on: 0.2, (False, False): 0.5}, model, 100.0)
    assert choice.genome == fract_on and choice.ops <= 100  # the real count decided
    assert any("rejected" in note for note in choice.notes)
    # nothing within the bound but the original: the original, and a note that says so
    choice = choose_within({both: 0.01}, model, 100.0)
    assert not any(choice.genome) and "original is returned" in choice.notes[-1]


@pytest.fixture(scope="module")
def free() -> TuneResult:
    """The tiny shader tuned with --pareto and no bound."""
    return tune(_program(), _options(CostBound(pareto=True)))


def test_tune_respects_a_bound_on_the_real_count(free: TuneResult) -> None:
    program = _program()
    assert free.cost is not None and free.cost.limit is None
    all_on = free.cost.ops
    limit_ratio = 0.8 * all_on / free.cost.supersampled  # tighter than the unbounded result
    bounded = tune(program, _options(CostBound(max_cost_16spp=limit_ratio)))
    c = bounded.cost
    assert c is not None and c.limit == pytest.approx(limit_ratio * c.supersampled)
    assert c.ops <= c.limit
    assert shader_cost(bounded.glsl).ops <= c.limit  # the emitted text, counted on its own
    # the Pareto front of the free run: non-dominated by real count, L2 falling as cost rises
    front = free.cost.pareto
    assert front and all(a.ops < b.ops and a.error > b.error for a, b in zip(front, front[1:]))
    log = tune_log(free, "tiny.glsl")
    assert [p["ops"] for p in log["cost"]["pareto"]] == [p.ops for p in front]
    data = pareto_data(json.loads(json.dumps(log)))
    assert data is not None and pareto_plot(data, "tiny").startswith(b"\x89PNG")


def test_the_report_draws_the_front_of_a_tune_log(free: TuneResult, tmp_path: Path) -> None:
    from test_report_results import small_results

    from bandlimit.report.html import report_html
    from bandlimit.report.results import load_results

    out = tmp_path / "tiny"
    small_results(out, tmp_path / "cache")
    [plain] = load_results(out)
    before = report_html([plain])
    write_log(out / "tiny.tune.json", free, "tiny.glsl")
    (out / "other.tune.json").write_text("{}")  # a log without a front draws nothing
    [results] = load_results(out)
    text = report_html([results])
    assert "error versus static cost" not in before
    assert text.count("error versus static cost") == 1
    assert text.count("<tr") == before.count("<tr") + 1 + len(free.cost.pareto)  # type: ignore[union-attr]


def test_cli_refuses_a_bound_below_the_original(tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "s.glsl"
    shader.write_text(TINY)
    out = tmp_path / "o.glsl"
    assert main(["tune", str(shader), "-o", str(out), "--max-cost", "0.5", "--res", "16",
                 "--gt-spp", "16"]) == 2
    assert "below the original's own cost" in capsys.readouterr().err
    assert not out.exists()
    with pytest.raises(SystemExit):
        main(["tune", str(shader), "-o", str(out), "--max-cost-16spp", "0"])


def _result(costs: dict[str, int], l2: dict[str, float]) -> ShaderResult:
    return ShaderResult("s", 1, {"ours": 1}, {m: MethodScore(e, e, 30.0, 1.0) for m, e in l2.items()},
                        0.0, 0.0, 1, {}, 0.0,
                        cost={m: ShaderCost(ops, 0, ops) for m, ops in costs.items()})


def test_cheapest_within_ten_percent_of_the_best_error() -> None:
    r = _result({"1spp": 10, "16spp": 200, "ours_tune": 50, "ours_compile": 120},
                {"1spp": 0.5, "16spp": 0.105, "ours_tune": 0.109, "ours_compile": 0.1})
    assert cheapest_near_best(r) == ("ours_tune", 0.25)
    r = _result({"1spp": 10, "16spp": 200, "ours_tune": 50},
                {"1spp": 0.5, "16spp": 0.1, "ours_tune": 0.2})
    assert cheapest_near_best(r) == ("16spp", 1.0)  # ours 2× the best error: not near it
    assert cheapest_near_best(_result({}, {"16spp": 0.1})) is None


class _Counts:
    """A cost model whose estimate and real count are given per genome (what BudgetedFitness
    reads of CostModel: estimate, known, real)."""

    def __init__(self, estimates: dict[tuple[int, ...], float], real: dict[tuple[int, ...], int]):
        self.estimates, self.counts, self.taken = estimates, real, set()

    def estimate(self, genome):  # type: ignore[no-untyped-def]
        return self.estimates[genome]

    def known(self, genome):  # type: ignore[no-untyped-def]
        return self.counts[genome] if genome in self.taken else None

    def real(self, genome):  # type: ignore[no-untyped-def]
        self.taken.add(genome)
        return self.counts[genome]


def test_a_genome_estimated_near_the_bound_is_decided_by_its_real_count() -> None:
    """Within NEAR_BOUND of the bound the estimate cannot tell (±15%): such a genome is counted
    for real before it is rendered or refused; far from it, the estimate decides alone."""
    from bandlimit.search.budget import NEAR_BOUND, NEAR_SECONDS

    over_fits, under_breaks, far_over, far_under = (1, 0), (0, 1), (1, 1), (0, 0)
    model = _Counts({over_fits: 110.0, under_breaks: 95.0, far_over: 1000.0, far_under: 20.0},
                    {over_fits: 90, under_breaks: 104, far_over: 50, far_under: 500})
    rendered: list[tuple[int, ...]] = []
    fit = BudgetedFitness(lambda g: rendered.append(g) or 0.1, model, 100.0)  # type: ignore[arg-type]
    assert 110.0 <= 100.0 * (1.0 + NEAR_BOUND) and 95.0 >= 100.0 * (1.0 - 0.5 * NEAR_BOUND)
    assert fit(over_fits) == 0.1 and rendered == [over_fits]  # estimated over, counts within
    assert fit(under_breaks) >= INFEASIBLE and rendered == [over_fits]  # the converse
    # far from the bound the estimate decides (even where, as here, it is wrong): no count
    assert fit(far_over) >= INFEASIBLE and fit(far_under) == 0.1
    assert fit.near_counts == 2 and model.taken == {over_fits, under_breaks}
    # the counting time is capped: past NEAR_SECONDS the estimate decides again
    fit.near_seconds = NEAR_SECONDS
    model.taken.clear()
    fit._scores.clear()  # noqa: SLF001
    assert fit(over_fits) >= INFEASIBLE and not model.taken
