"""Measure the compiler on the real-world corpus: a thin call of `bandlimit bench --suite corpus`.

    PYTHONPATH=src .venv/bin/python scripts/corpus_report.py [--res 64] [--gt-spp 256]
        [--views train] [--dir tests/corpus/realworld] [--only NAME,NAME] [--tune-s S]
        [--json OUT.json]

The measurement is `bandlimit.bench.corpus` (one piece of code): per shader the L2 of 1 spp,
16 spp, the verified and the unverified compile (and a tune with `--tune-s`), non-finite
pixels, the verification's decisions; then the summary's rates. This script only exposes the
bench's resolution, ground truth and views, which the CLI keeps at its two presets.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

from bandlimit.bench.corpus import CORPUS_DIR, CorpusOptions, run_corpus
from bandlimit.bench.corpus_table import markdown, to_json


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", type=Path, default=CORPUS_DIR)
    parser.add_argument("--res", type=int, default=64)
    parser.add_argument("--gt-spp", type=int, default=256)
    parser.add_argument("--views", default="train", choices=["train", "validation", "all"])
    parser.add_argument("--only", default="", help="comma-separated shader names (default all)")
    parser.add_argument("--tune-s", type=float, default=None, help="tune budget (default: no tune)")
    parser.add_argument("--json", type=Path, help="also write the bench's JSON document")
    args = parser.parse_args()
    options = replace(CorpusOptions(), resolution=args.res, gt_spp=args.gt_spp, views=args.views,
                      tune_s=args.tune_s)
    only = tuple(n for n in args.only.split(",") if n)
    result = run_corpus(str(args.dir), options, only=only,
                        events=lambda line: print(line, file=sys.stderr, flush=True))
    print(markdown(result))
    if args.json:
        args.json.write_text(json.dumps(to_json(result), indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
