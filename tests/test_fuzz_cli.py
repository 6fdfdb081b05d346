"""The CLI fuzz target of issue 17 ("Also"): mutated corpus shaders and byte edits through
`bandlimit check` and `compile` never end in a traceback, a hang, an exit code other than 0 or
2, an unclear diagnostic, a changed input, a stray file or an invalid output.

The harness is tested on made-up outcomes first (each promise it checks can be seen broken),
the worker on fake commands (a traceback, an exit code, a spin, a crash), then 500 seeded cases
run through the real CLI, none of which may fail. The classes the fuzzer found (markup in
echoed paths, a RecursionError on long sums) are fixed; their minimal reproducers are below.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

import pytest

from bandlimit.bench.cli_fuzz import (
    Invocation,
    judge,
    judge_stderr,
    minimise,
    plan,
    run_case,
    validate_output,
)
from bandlimit.bench.cli_mutations import BYTE_MUTATIONS, TEXT_MUTATIONS, corpus, mutant
from bandlimit.bench.cli_runner import Outcome, WorkerRunner
from bandlimit.cli import main as cli_main

ROOT = Path(__file__).resolve().parents[1]
CASES = 500  # seeds 0..499; `scripts/fuzz_cli.py N` runs any number (the same seeds first)


# -- the generator -----------------------------------------------------------------------------

def test_mutants_are_deterministic_across_processes() -> None:
    datas = [mutant(s).data for s in range(20)]
    assert datas == [mutant(s).data for s in range(20)]
    assert len(set(datas)) == 20
    code = "from bandlimit.bench.cli_mutations import mutant; import sys; " \
           "sys.stdout.buffer.write(mutant(7).data)"
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "PYTHONHASHSEED": "4321"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, env=env, check=True)
    assert out.stdout == datas[7]


def test_mutants_cover_every_mutation_and_the_whole_corpus() -> None:
    mutants = [mutant(s) for s in range(CASES)]
    ops = Counter(op for m in mutants for op in m.ops)
    assert set(ops) == set(TEXT_MUTATIONS) | set(BYTE_MUTATIONS)
    assert len(corpus()) > 100
    assert len({m.base for m in mutants}) > 0.9 * len(corpus())
    assert any(b"\0" in m.data for m in mutants) and any(b"\r\n" in m.data for m in mutants)
    assert sum(not _utf8(m.data) for m in mutants) > 10  # invalid UTF-8 is common enough
    assert sum(m.name != "shader.glsl" for m in mutants) > 10


def _utf8(data: bytes) -> bool:
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return True


def test_the_plan_runs_check_compile_and_sometimes_the_verified_compile() -> None:
    plans = [plan(s, 10) for s in range(100)]
    assert all([i.command for i in p[:2]] == ["check", "compile"] for p in plans)
    assert all("--no-verify" in p[1].options for p in plans)
    assert sum(len(p) == 3 for p in plans) == 10
    assert len({p[1].options for p in plans}) > 10


# -- the judge, on made-up outcomes ------------------------------------------------------------

def _kinds(outcome: Outcome, named: Sequence[str] = ()) -> list[str]:
    return [symptom for symptom, _ in judge_stderr(outcome, ["/d/in.glsl", "/d/out.glsl"], named)]


def test_the_judge_accepts_what_the_cli_promises() -> None:
    assert _kinds(Outcome(0, "ok", "", 0.1)) == []
    assert _kinds(Outcome(2, "", "/d/in.glsl:3:14: error: bad\n   3 | x\n", 0.1)) == []
    assert _kinds(Outcome(2, "", "warning: w\n/d/out.glsl: error: cannot write\n", 0.1)) == []
    assert _kinds(Outcome(2, "", "--sites: error: no site 3\n", 0.1), ["--sites"]) == []


def test_the_judge_sees_each_broken_promise() -> None:
    tb = 'Traceback (most recent call last):\n  File "/x/a.py", line 3, in f\nKeyError: 1\n'
    assert _kinds(Outcome(1, "", tb, 0.1)) == ["traceback"]
    assert judge_stderr(Outcome(1, "", tb, 0.1), [])[0][1] == "KeyError at a.py:3"
    assert _kinds(Outcome(1, "", "oops\n", 0.1)) == ["exit code"]
    assert _kinds(Outcome(-9, "", "", 30.0, timed_out=True)) == ["hang"]
    assert _kinds(Outcome(-11, "", "", 0.1)) == ["crash"]
    assert _kinds(Outcome(2, "", "<input>: error: [Errno 28]\n", 0.1)) == ["diagnostic"]
    assert _kinds(Outcome(2, "", "/tmp/x.glsl:2:1: error: x\n", 0.1)) == ["diagnostic"]
    assert _kinds(Outcome(2, "", "/d/in.glsl: warning: x\n", 0.1)) == ["diagnostic"]
    assert _kinds(Outcome(2, "", "--sites: error: x\n", 0.1)) == ["diagnostic"]  # not an option
    leak = "/x/fold.py:30: RuntimeWarning: overflow\n"
    assert _kinds(Outcome(0, "", leak, 0.1)) == ["internal warning"]


def test_the_judge_checks_files_and_outputs(tmp_path: Path) -> None:
    for sub in ("in", "out", "tmp"):
        (tmp_path / sub).mkdir()
    shader, output = tmp_path / "in" / "s.glsl", tmp_path / "out" / "o.glsl"
    shader.write_text("vec3 shade(vec2 p) { return vec3(p, 0.0); }\n")
    from bandlimit.bench.cli_fuzz import digest
    before = digest(shader)
    inv = Invocation("compile", ("--no-verify",))

    def symptoms(rc: int = 0) -> list[str]:
        return [f.detail for f in judge(0, inv, Outcome(rc, "", "", 0.1), tmp_path, shader,
                                        before, output)]
    assert symptoms() == ["exit N but no output file"]
    output.write_text("vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) { return vec3(p, 0.0); }\n")
    assert symptoms() == []
    output.write_text("vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) { return p; }\n")
    assert symptoms()[0].startswith("output does not validate")
    shader.write_text("changed")
    (tmp_path / "tmp" / "bandlimit-glslang-x").write_text("")
    (tmp_path / "out" / ".o.glsl.abcdef.tmp").write_text("")
    found = symptoms(2)
    assert "the input file changed" in found
    assert any(f.startswith("stray files left") and "tmp" in f for f in found), found


def test_compiled_output_of_every_kind_validates(tmp_path: Path) -> None:
    """The output check of the judge on real outputs: shade, Shadertoy and main() inputs."""
    names = ["checker2", str(ROOT / "tests/corpus/realworld/fbm_clouds.glsl"),
             str(ROOT / "tests/corpus/realworld/checker_step_xor.glsl")]
    for name in names:
        out = tmp_path / "o.glsl"
        assert cli_main(["compile", name, "-o", str(out), "--no-verify"]) == 0
        assert validate_output(out.read_text()) == ""


def test_minimise_keeps_the_failure_and_drops_the_rest() -> None:
    data = b"".join(f"line {i}\n".encode() for i in range(40)) + b"BAD\n" + b"tail\n" * 5
    small = minimise(data, lambda d: b"BAD" in d, budget=500)
    assert small == b"BAD"
    assert minimise(data, lambda d: b"BAD" in d, budget=3) != b"BAD"  # the budget holds


# -- the worker, on fake commands --------------------------------------------------------------

def fake_main(argv: Sequence[str]) -> int:
    """A stand-in for `bandlimit.cli.main` (module-level: the worker imports it by name)."""
    if argv[0] == "print":
        print("to stdout")
        print("to stderr", file=sys.stderr)
        return 2
    if argv[0] == "raise":
        raise KeyError("boom")
    if argv[0] == "exit":
        sys.exit(3)
    if argv[0] == "spin":
        while True:
            pass
    if argv[0] == "segv":
        os.kill(os.getpid(), signal.SIGSEGV)
    return 0


def test_the_worker_captures_output_tracebacks_hangs_and_crashes(tmp_path: Path) -> None:
    runner = WorkerRunner(fake_main, tmp_path, tmp_path)
    try:
        runner.warm_up(["ok"])
        assert (o := runner.run(["print"], 60.0)).rc == 2 and o.stdout == "to stdout\n"
        assert o.stderr == "to stderr\n"
        o = runner.run(["raise"], 60.0)
        assert o.rc == 1 and "Traceback" in o.stderr and "KeyError: 'boom'" in o.stderr
        assert runner.run(["exit"], 60.0).rc == 3
        start = time.perf_counter()
        assert runner.run(["spin"], 1.0).timed_out
        assert time.perf_counter() - start < 20
        assert runner.run(["segv"], 60.0).rc == -signal.SIGSEGV
        assert runner.run(["ok"], 60.0).rc == 0  # a fresh worker after each kill
        assert runner.starts == 3
    finally:
        runner.close()


# -- the fuzz target ---------------------------------------------------------------------------

@pytest.mark.slow
def test_fuzz_cli_cases(tmp_path: Path) -> None:
    (tmp_path / "case" / "tmp").mkdir(parents=True)
    runner = WorkerRunner(cli_main, tmp_path / "case" / "tmp", tmp_path / "cache")
    runner.warm_up(["check", "checker2"])
    try:
        results = [run_case(seed, runner, tmp_path / "case") for seed in range(CASES)]
    finally:
        runner.close()
    failures = [f"seed {f.seed}: {f.describe()}\n{f.stderr[-400:]}"
                for r in results for f in r.failures]
    assert failures == []
    exits = Counter(o.rc for r in results for _, o in r.outcomes)
    assert exits[0] > 0.1 * CASES and exits[2] > CASES  # both accepted and rejected inputs


# -- minimal reproducers of the classes the fuzzer found (issue 17 items 1 and 2) -------------

SHADE = "vec3 shade(vec2 p) {\n    return vec3(step(0.5, fract(p.x)));\n}\n"


@pytest.mark.parametrize("name", ["[x].glsl", ":x:.glsl", "[bold]x.glsl"])
def test_a_path_with_markup_is_echoed_as_it_is(name: str, tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / name
    shader.write_text(SHADE)
    assert cli_main(["check", str(shader)]) == 0
    assert capsys.readouterr().out.startswith(f"{shader}: ok")
    shader.write_text("vec3 shade(vec2 p) { return vec3(undefined_name); }\n")
    assert cli_main(["check", str(shader)]) == 2
    assert capsys.readouterr().err.startswith(f"{shader}:1:")


@pytest.mark.parametrize("terms", [300, 3000])
def test_a_long_sum_compiles(terms: int, tmp_path: Path) -> None:
    shader = tmp_path / "sum.glsl"
    total = " + ".join(["p.y"] * terms)
    shader.write_text("vec3 shade(vec2 p) {\n    float s = fract(p.x * 10.0) - (" + total
                      + ");\n    return vec3(step(s * s, 0.2));\n}\n")
    out = tmp_path / "sum_bl.glsl"
    assert cli_main(["compile", str(shader), "-o", str(out), "--no-verify"]) == 0
    assert validate_output(out.read_text()) == ""


def test_a_range_of_billions_of_periods_is_not_enumerated(tmp_path: Path) -> None:
    # fuzz seed 3330 (bricks with a changed number): `mod(x, 1e38)` has range [0, 1e38], and
    # asking whether `mod(xm + 10, 20)` is affine over it listed 5e36 breaks (ValueError)
    shader = tmp_path / "huge_range.glsl"
    shader.write_text("vec3 shade(vec2 p) {\n    float xm = mod(p.x * 20.0, 1e38);\n"
                      "    return vec3(mod(xm + 10.0, 20.0) / 20.0);\n}\n")
    assert cli_main(["check", str(shader)]) == 0
    out = tmp_path / "huge_range_bl.glsl"
    assert cli_main(["compile", str(shader), "-o", str(out), "--no-verify"]) == 0
    assert validate_output(out.read_text()) == ""


def test_a_worker_counts_its_own_memory_not_its_parents(tmp_path: Path) -> None:
    """The worker's peak is its own: a parent that once held more than the limit does not make
    every call restart it (`getrusage`'s maxrss keeps the parent's at the spawn's exec; under a
    3-GB pytest process every call of the CLI fuzz cases restarted the worker)."""
    held = bytearray(700 * 1024 * 1024)  # the parent's peak resident size passes 600 MiB
    held[::4096] = b"\x01" * len(held[::4096])
    runner = WorkerRunner(fake_main, tmp_path, tmp_path, memory_mib=600.0)
    try:
        outcomes = [runner.run(["ok"], 60.0) for _ in range(3)]
        assert all(o.rc == 0 and 0.0 < o.peak_mib < 600.0 for o in outcomes), outcomes
        assert runner.starts == 1
    finally:
        runner.close()
        del held
