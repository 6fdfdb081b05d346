"""The CLI fuzz target of issue 17: N mutated shaders through `bandlimit check` and `compile`.

Usage: .venv/bin/python scripts/fuzz_cli.py N [--seed S] [--verify-every K] [--subprocess]
                                              [--budget B] [--out DIR] [--time-limit T]

Runs cases S .. S+N-1 of `bench/cli_fuzz.run_case`: each mutant (`bench/cli_mutations`) through
`check`, `compile --no-verify` (options drawn per seed) and, for every K-th seed (default 10;
0: never), the verified `compile`, each with a 10 s timeout, in one worker process (or, with
`--subprocess`, `python -m bandlimit.cli` per call). Prints progress, a summary (cases,
invocations, seconds, throughput, failures by class) and each failure class once with its
first seed, minimised (at most B predicate runs; 0: no minimising); writes each class's first
input and its minimised form to DIR (default fuzz-cli-failures/) and DIR/summary.json.
`--time-limit T` (or Ctrl-C) stops early; the summary covers the cases run.
Exit status 1 when anything failed.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from bandlimit.bench.cli_fuzz import CaseResult, Failure, minimise, run_case, still_fails
from bandlimit.bench.cli_runner import Runner, SubprocessRunner, WorkerRunner
from bandlimit.cli import main as cli_main


def make_runner(use_subprocess: bool, root: Path) -> Runner:
    tmp, cache = root / "case" / "tmp", root / "cache"
    tmp.mkdir(parents=True, exist_ok=True)
    cache.mkdir(parents=True, exist_ok=True)
    if use_subprocess:
        return SubprocessRunner(tmp, cache)
    runner = WorkerRunner(cli_main, tmp, cache)
    runner.warm_up(["check", "checker2"])
    return runner


def summary(results: list[CaseResult], seconds: float) -> str:
    calls = sum(len(r.outcomes) for r in results)
    by_command = Counter(inv.command for r in results for inv, _ in r.outcomes)
    exits = Counter(o.rc for r in results for _, o in r.outcomes)
    failures = [f for r in results for f in r.failures]
    classes = Counter(f.key for f in failures)
    lines = [f"cases {len(results)}, invocations {calls} {dict(sorted(by_command.items()))}",
             f"  {seconds:.1f} s: {len(results) / seconds:.2f} cases/s, "
             f"{calls / seconds:.2f} invocations/s",
             f"  exit codes {dict(sorted(exits.items()))}",
             f"  failing cases {sum(bool(r.failures) for r in results)}, "
             f"failures {len(failures)}, classes {len(classes)}"]
    for key, n in classes.most_common():
        lines.append(f"  {n:>5} x  {' | '.join(key)}")
    return "\n".join(lines)


def report_class(first: Failure, result: CaseResult, runner: Runner, root: Path, out: Path,
                 budget: int) -> dict[str, object]:
    m = result.mutant
    small = m.data
    if budget > 0:
        small = minimise(m.data, still_fails(runner, first, m.name, root / "case"), budget)
    stem = f"seed{m.seed}_{first.invocation.command}_{first.symptom.replace(' ', '-')}"
    (out / f"{stem}.input").write_bytes(m.data)
    (out / f"{stem}.min").write_bytes(small)
    print(f"\n== {first.describe()}\n   {m.describe()} (file name {m.name!r})\n"
          f"   minimal input ({len(small)} of {len(m.data)} bytes): {small[:400]!r}\n"
          f"   stderr: {first.stderr.strip()[-600:]}", flush=True)
    return {"seed": m.seed, "invocation": first.invocation.describe(), "symptom": first.symptom,
            "detail": first.detail, "name": m.name, "minimal": small.decode("utf-8", "replace"),
            "stderr": first.stderr[-2000:]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("count", type=int)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--verify-every", type=int, default=10)
    ap.add_argument("--subprocess", action="store_true", help="a fresh interpreter per call")
    ap.add_argument("--budget", type=int, default=150, help="predicate runs per minimisation")
    ap.add_argument("--out", type=Path, default=Path("fuzz-cli-failures"))
    ap.add_argument("--time-limit", type=float, default=0.0,
                    help="stop starting cases after this many seconds (0: no limit)")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="bandlimit-cli-fuzz-") as tmp:
        root = Path(tmp)
        runner = make_runner(args.subprocess, root)
        try:
            return run(args, runner, root)
        finally:
            runner.close()


def run(args: argparse.Namespace, runner: Runner, root: Path) -> int:
    start, results = time.perf_counter(), []
    first: dict[tuple[str, str, str], tuple[Failure, CaseResult]] = {}
    try:
        for seed in range(args.seed, args.seed + args.count):
            if args.time_limit and time.perf_counter() - start > args.time_limit:
                print(f"time limit: stopped before seed {seed}", flush=True)
                break
            result = run_case(seed, runner, root / "case", args.verify_every)
            results.append(result)
            for f in result.failures:
                if f.key not in first:
                    first[f.key] = (f, result)
                    print(f"seed {seed}: new failure class: {f.describe()}", flush=True)
            if len(results) % 100 == 0:
                print(f"[{len(results)} cases, {len(first)} failure classes, "
                      f"{time.perf_counter() - start:.0f} s]", flush=True)
    except KeyboardInterrupt:  # the summary of the cases run so far
        print(f"interrupted after {len(results)} cases", flush=True)
    elapsed = time.perf_counter() - start
    if not results:
        return 0
    text = summary(results, elapsed)
    print(text, flush=True)
    classes = [report_class(f, r, runner, root, args.out, args.budget) for f, r in first.values()]
    (args.out / "summary.json").write_text(json.dumps(
        {"first_seed": args.seed, "count": len(results), "verify_every": args.verify_every,
         "subprocess": args.subprocess, "seconds": elapsed, "summary": text,
         "classes": classes}, indent=1), encoding="utf-8")
    return 1 if first else 0


if __name__ == "__main__":
    raise SystemExit(main())
