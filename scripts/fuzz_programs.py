"""Differential testing of `bandlimit compile` on random programs.

Usage: .venv/bin/python scripts/fuzz_programs.py N [--seed S] [--res R] [--gt-spp K]
                                                 [--views SET:I,...] [--unseen]
                                                 [--out DIR] [--reduce [--budget B]] [--static]

Checks N programs of `bench/programs.random_program` from seed S on (a seed whose original is
NaN/Inf somewhere on the plane is skipped and the next seed taken; the skips are listed): the
front end accepts it, the default compile output validates with glslangValidator, and — unless
`--static` — rendered on the plane scene at R×R (3 views, a K-spp Gaussian ground truth) the
output is finite and its L2 is at most 1.02 × the aliased 1-spp L2 (+ 1/1024). `--views`
names the scene views (`train:0,train:2,validation:1`, the default); `--unseen` is the second
configuration `fuzzing.UNSEEN` (32², validation views 0, 2, 4), which no verification view
resembles. Prints progress
and a summary (the worst 10 with their seeds); writes each failing program to DIR/seed<N>.glsl
and, with `--reduce`, its reduction to DIR/seed<N>_<stage>_<calls>.glsl (the form kept in
tests/corpus/fuzz/), and DIR/summary.json.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from bandlimit.bench.fuzzing import (
    UNSEEN,
    FuzzSettings,
    ProgramCheck,
    called_names,
    check_program,
    fuzz_seeds,
    reduce_program,
    regression_text,
    same_failure,
)
from bandlimit.bench.programs import program_text, random_program, random_tree


def summary(results: list[tuple[int, ProgramCheck]], seconds: float) -> str:
    stages = Counter(r.stage for _, r in results)
    tested = [(s, r) for s, r in results if r.stage != "original-nonfinite"]
    validated = [r for _, r in tested if r.stage not in ("rejected", "crash", "invalid")]
    finite = [r for r in validated if r.stage != "nonfinite"]
    worse = [(s, r) for s, r in tested if r.stage == "worse"]
    skipped = [s for s, r in results if r.stage == "original-nonfinite"]
    lines = [f"programs {len(tested)} ({seconds:.0f} s, {seconds / max(1, len(tested)):.2f} s each)",
             f"  front end accepts      {len(tested) - stages['rejected'] - stages['crash']}",
             f"  output validates       {len(validated)}",
             f"  output finite          {len(finite)}",
             f"  compiled L2 > 1.02 x 1 spp  {len(worse)}",
             f"  stages                 {dict(sorted(stages.items()))}",
             f"  skipped seeds (original non-finite): {skipped or '-'}"]
    ranked = sorted(tested, key=lambda sr: -_badness(sr[1]))[:10]
    lines.append("worst 10:  seed  stage  L2 compiled  L2 1spp  ratio")
    for seed, r in ranked:
        lines.append(f"  {seed:>6}  {r.stage:<10} {r.l2_compiled:>9.4f} {r.l2_1spp:>8.4f} {r.ratio:>8.2f}"
                     + (f"  {r.message[:80]}" if r.failed and r.stage != "worse" else ""))
    return "\n".join(lines)


def _badness(r: ProgramCheck) -> float:
    if r.stage in ("rejected", "crash", "invalid", "nonfinite"):
        return math.inf
    excess = r.l2_compiled - r.l2_1spp
    return excess if math.isfinite(excess) else -math.inf


def reduce_failure(seed: int, check: ProgramCheck, settings: FuzzSettings, out: Path,
                   budget: int = 600) -> Path:
    small = reduce_program(random_tree(seed), same_failure(check, settings), budget)
    source = program_text(small)
    reduced = check_program(source, settings)
    stem = "_".join([f"seed{seed}", check.stage.replace("-", ""), *called_names(small)[:3]])
    path = out / f"{stem}.glsl"
    path.write_text(regression_text(seed, check, reduced, source), encoding="utf-8")
    return path


def _views(text: str) -> tuple[tuple[str, int], ...]:
    pairs = [item.split(":") for item in text.split(",") if item]
    if not pairs or any(len(p) != 2 or p[0] not in ("train", "validation") or not p[1].isdigit()
                        for p in pairs):
        raise argparse.ArgumentTypeError(f"views must be SET:INDEX,... with SET train or validation: {text!r}")
    return tuple((name, int(index)) for name, index in pairs)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("count", type=int)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--res", type=int, default=FuzzSettings().resolution)
    ap.add_argument("--gt-spp", type=int, default=FuzzSettings().gt_spp)
    ap.add_argument("--out", type=Path, default=Path("fuzz-failures"))
    ap.add_argument("--reduce", action="store_true", help="reduce each failure to a minimal shader")
    ap.add_argument("--budget", type=int, default=600, help="predicate calls per reduction")
    ap.add_argument("--static", action="store_true", help="front end, compile and glslang only")
    ap.add_argument("--views", type=_views, default=FuzzSettings().views,
                    help="scene views as SET:INDEX,... (default train:0,train:2,validation:1)")
    ap.add_argument("--unseen", action="store_true", help="the second configuration (32², validation 0, 2, 4)")
    args = ap.parse_args()
    settings = (UNSEEN if args.unseen else
                FuzzSettings(resolution=args.res, gt_spp=args.gt_spp, views=args.views))
    args.out.mkdir(parents=True, exist_ok=True)
    start, results = time.perf_counter(), []
    for seed, check in fuzz_seeds(args.count, args.seed, settings, render=not args.static):
        results.append((seed, check))
        if check.failed:
            (args.out / f"seed{seed}.glsl").write_text(
                f"// seed {seed}: {check.stage} {check.message}\n" + random_program(seed), encoding="utf-8")
            print(f"seed {seed}: {check.stage} {check.message[:100]}", flush=True)
        if len(results) % 25 == 0:
            fails = sum(r.failed for _, r in results)
            print(f"[{len(results)} programs, {fails} failing, {time.perf_counter() - start:.0f} s]", flush=True)
    elapsed = time.perf_counter() - start
    print(summary(results, elapsed), flush=True)
    (args.out / "summary.json").write_text(json.dumps(
        {"settings": {"res": settings.resolution, "gt_spp": settings.gt_spp, "first_seed": args.seed,
                      "views": [list(v) for v in settings.views]},
         "results": {str(s): r.to_json() for s, r in results}}, indent=1), encoding="utf-8")
    if args.reduce:
        for seed, check in results:
            if check.failed:
                print(f"reduced seed {seed} -> {reduce_failure(seed, check, settings, args.out, args.budget)}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
