"""Measure the compiler on the real-world corpus with the eval protocol (not run in CI).

    PYTHONPATH=src .venv/bin/python scripts/corpus_report.py [--res 64] [--gt-spp 256]
        [--views train] [--dir tests/corpus/realworld] [--only NAME,NAME] [--json OUT.json]

For each shader, what `bandlimit compile` (defaults) then `bandlimit eval --res R --gt-spp N`
would report: L2 of the aliased original (1 spp), of 16 Gaussian spp and of the compiled
output, their ratio, and the compiled output's non-finite pixels (counted before scoring; an
L2 with NaN in it is NaN). Prints a markdown table, then the rates: compiled worse than 1.02 x
1 spp, better than 16 spp, and the ten worst ratios. Run times are not measured (one frame at
the evaluation resolution). Shaders render one after another in this process.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import load_shader
from bandlimit.render.evaluate import evaluate

ROOT = Path(__file__).resolve().parents[1]
WORSE = 1.02  # the acceptance margin of issue 13: compiled L2 <= 1.02 x the 1-spp L2


@dataclass(frozen=True)
class Row:
    name: str
    l2_1spp: float
    l2_16spp: float
    l2_compiled: float
    noise_floor: float
    nonfinite: int  # pixels of the compiled output with a NaN/Inf channel, all views
    error: str = ""  # why there is no measurement (a diagnostic, a compiler exception)
    seconds: float = 0.0

    @property
    def ratio(self) -> float:
        """Compiled / 1 spp; NaN output or a failed compile ranks as infinitely bad."""
        if self.error or not math.isfinite(self.l2_compiled):
            return math.inf
        return self.l2_compiled / max(self.l2_1spp, 1e-12)


def measure(path: Path, root: Path, res: int, gt_spp: int, views: str) -> Row:
    """One shader: compile with defaults, evaluate original and output on the plane scene."""
    start = time.perf_counter()
    nan = math.nan
    name = path.relative_to(root).with_suffix("").as_posix()
    try:
        program = load_shader(path)
        original = emit_program(program, EmitOptions(as_kind="shade"))
        candidate = compile_program(program, CompileOptions(as_shade=True)).glsl
    except BandlimitError as exc:
        return Row(name, nan, nan, nan, nan, 0, f"diagnostic: {exc}".splitlines()[0])
    except Exception as exc:  # noqa: BLE001 -- a compiler bug is a measurement too: report it, go on
        return Row(name, nan, nan, nan, nan, 0, f"{type(exc).__name__}: {exc}")
    result = evaluate(original, candidate, views=views, resolution=res, gt_spp=gt_spp,  # type: ignore[arg-type]
                      frames=1, timing_resolution=None, keep_images=True, progress=False)
    images = result.images["bandlimited"]
    nonfinite = sum(int(np.count_nonzero(~np.isfinite(img).all(axis=-1))) for img in images)
    m = result.methods
    return Row(name, m["1spp"].l2, m["16spp"].l2, m["bandlimited"].l2, result.noise_floor,
               nonfinite, seconds=time.perf_counter() - start)


def _num(x: float) -> str:
    return "—" if math.isnan(x) else ("inf" if math.isinf(x) else f"{x:.4f}")


def table(rows: list[Row]) -> str:
    lines = ["| shader | L2 1 spp | L2 16 spp | L2 compiled | compiled / 1 spp | non-finite px |",
             "|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        compiled_nan = not r.error and math.isnan(r.l2_compiled)
        ratio = r.error or (f"{r.ratio:.2f}" if math.isfinite(r.ratio) else "NaN output")
        lines.append(f"| {r.name} | {_num(r.l2_1spp)} | {_num(r.l2_16spp)} | "
                     f"{'NaN' if compiled_nan else _num(r.l2_compiled)} | {ratio} | {r.nonfinite} |")
    return "\n".join(lines)


def summary(rows: list[Row]) -> str:
    measured = [r for r in rows if not r.error]
    worse = [r for r in rows if r.error or not r.l2_compiled <= WORSE * r.l2_1spp]
    better16 = [r for r in measured if r.l2_compiled < r.l2_16spp]
    nan_rows = [r for r in measured if r.nonfinite]
    finite = sorted(r.ratio for r in measured if math.isfinite(r.ratio))
    median = finite[len(finite) // 2] if finite else math.nan
    worst = sorted(rows, key=lambda r: r.ratio, reverse=True)[:10]
    worst_finite = sorted((r for r in measured if math.isfinite(r.ratio)), key=lambda r: r.ratio,
                          reverse=True)[:10]
    out = [(f"- shaders: {len(rows)} ({len(rows) - len(measured)} without a measurement: "
            f"{', '.join(r.name for r in rows if r.error) or 'none'})"),
           f"- compiled worse than {WORSE} x 1 spp (or failed, or NaN): **{len(worse)}** / {len(rows)}",
           f"- compiled better than 16 spp: **{len(better16)}** / {len(rows)}",
           (f"- compiled output with non-finite pixels: {len(nan_rows)} "
            f"({', '.join(f'{r.name} {r.nonfinite}' for r in nan_rows) or 'none'})"),
           f"- median compiled / 1 spp (finite ones): {median:.2f}",
           "- worst 10 (compiled / 1 spp): " + ", ".join(
               f"{r.name} {r.ratio:.2f}" if math.isfinite(r.ratio) else f"{r.name} (NaN/failed)"
               for r in worst),
           "- worst 10 finite (compiled / 1 spp): " + ", ".join(
               f"{r.name} {r.ratio:.2f}" for r in worst_finite)]
    return "\n".join(out)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", type=Path, default=ROOT / "tests" / "corpus" / "realworld")
    parser.add_argument("--res", type=int, default=64)
    parser.add_argument("--gt-spp", type=int, default=256)
    parser.add_argument("--views", default="train", choices=["train", "validation", "all"])
    parser.add_argument("--only", default="", help="comma-separated shader names (default all)")
    parser.add_argument("--json", type=Path, help="also write the rows as JSON")
    args = parser.parse_args()
    paths = sorted(args.dir.rglob("*.glsl"))  # thirdparty/ too
    if args.only:
        paths = [p for p in paths if p.stem in set(args.only.split(","))]
    rows = []
    for path in paths:
        rows.append(measure(path, args.dir, args.res, args.gt_spp, args.views))
        r = rows[-1]
        print(f"{r.name}: 1spp {_num(r.l2_1spp)} 16spp {_num(r.l2_16spp)} compiled "
              f"{_num(r.l2_compiled)} {r.error} ({r.seconds:.1f} s)", file=sys.stderr, flush=True)
    print(f"Real-world corpus, `--res {args.res} --gt-spp {args.gt_spp}`, {args.views} views, "
          f"compile defaults\n")
    print(table(rows) + "\n\n" + summary(rows))
    if args.json:
        args.json.write_text(json.dumps([asdict(r) for r in rows], indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
