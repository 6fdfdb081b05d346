"""The three.js client check (docs/threejs.md): built-in materials as three.js ShaderMaterials.

    PYTHONPATH=src .venv/bin/python scripts/threejs_check.py [--gt-frames 512] [--res 256]
        [--materials checker2,circles1,brick] [--geometries sphere,torusknot] [--out DIR]
        [--json FILE]

Draws each geometry × material in headless Chromium (three.js from clients/threejs, installed
by scripts/setup.sh) as the original at 1 spp and 16 Gaussian spp and the band-limited
material at 1 spp, and prints each one's L2 against the jittered ground truth. `--out` keeps
the page and every image. Exit status 0 when every case has ours below 16 spp and the page
logged no console error, 1 when not, 2 on bad arguments or a missing three.js.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import asdict, replace
from pathlib import Path

from bandlimit.report.threejs import (
    GEOMETRIES,
    MATERIALS,
    MissingThreeJs,
    ThreeOptions,
    format_table,
    run_check,
)


def _names(parser: argparse.ArgumentParser, text: str, known: tuple[str, ...],
           what: str) -> tuple[str, ...]:
    names = tuple(n for n in text.split(",") if n)
    unknown = [n for n in names if n not in known]
    if unknown or not names:
        parser.error(f"unknown {what} {', '.join(unknown) or '(none)'}; known: {', '.join(known)}")
    return names


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gt-frames", type=int, default=ThreeOptions.gt_frames)
    parser.add_argument("--res", type=int, default=ThreeOptions.resolution)
    parser.add_argument("--materials", default=",".join(MATERIALS))
    parser.add_argument("--geometries", default=",".join(GEOMETRIES))
    parser.add_argument("--out", type=Path, help="keep the page and the images here")
    parser.add_argument("--json", type=Path, help="write the results as JSON")
    args = parser.parse_args(argv)
    if args.gt_frames < 2 or not 16 <= args.res <= 2048:
        parser.error("--gt-frames must be at least 2 and --res in [16, 2048]")
    options = replace(ThreeOptions(), gt_frames=args.gt_frames, resolution=args.res,
                      materials=_names(parser, args.materials, MATERIALS, "material"),
                      geometries=_names(parser, args.geometries, tuple(GEOMETRIES), "geometry"))
    try:
        with tempfile.TemporaryDirectory(prefix="bandlimit-threejs-") as scratch:
            directory = args.out or Path(scratch)
            directory.mkdir(parents=True, exist_ok=True)
            result = run_check(options, directory, images=args.out is not None)
    except MissingThreeJs as e:
        print(f"threejs_check: {e}", file=sys.stderr)
        return 2
    print(format_table(result))
    if args.json:
        record = {"revision": result.revision, "renderer": result.renderer,
                  "problems": list(result.problems), "passed": result.passed,
                  "options": {k: v for k, v in asdict(options).items() if k != "three_dir"},
                  "cases": [asdict(c) for c in result.cases]}
        args.json.write_text(json.dumps(record, indent=2) + "\n")
    return 0 if result.passed else 1


if __name__ == "__main__":
    sys.exit(main())
