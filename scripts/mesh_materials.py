"""Corpus shaders as three.js materials on the shipped mesh (issue 16, acceptance).

    PYTHONPATH=src .venv/bin/python scripts/mesh_materials.py [--count 20] [--res 96]
        [--gt-spp 512] [--views train] [--scale 128,16] [--mesh FILE.obj] [--out DIR]
        [--json FILE]

Takes the first `--count` files of `tests/corpus/realworld/` (sorted by name) whose header
says `entry: vec3 shade(vec2 p)` — no choosing among them — and rewrites each as a three.js
`ShaderMaterial` fragment shader: its `shade` renamed `material`, a `varying vec2 vUv;`, and

    void main() { gl_FragColor = vec4(material(vUv * vec2(SX, SY)), 1.0); }

(`--scale`: 128 × 16 puts about 16 units of p on each world unit of the torus knot's length
and of its girth, so features of period 1 are a few pixels wide at 96²). Each material is
compiled as `bandlimit compile` does (the drop-in, verified on the plane: `verified_compile`;
`--no-verify` skips that; `--verify-on-mesh` verifies on the mesh, as `compile --geometry
MESH`), both outputs (verified and every site replaced) are validated with
glslangValidator as three.js compiles them (`THREE_FRAGMENT_PRELUDE`), and both are scored on
the mesh: L2 against the jittered ground truth over covered pixels, beside 1 spp and 16 spp
(`render.evaluate.evaluate`, no timing); "ours" is the verified one. Prints a table and the
pass count (a pass: validates and L2 below 1 spp's); `--json` writes the rows, `--out` the
materials.
Exit 0 when every material passes, 1 when not.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.front.glsl import parse_shader
from bandlimit.glslang import errors
from bandlimit.inputs import THREE_FRAGMENT_PRELUDE
from bandlimit.render.evaluate import evaluate
from bandlimit.render.groundtruth import GroundTruthCache
from bandlimit.render.scene import scene_for
from bandlimit.search.verify import VerifyOptions, verified_compile

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests/corpus/realworld"
MESH = ROOT / "src/bandlimit/shaders/meshes/torusknot.obj"
ENTRY = "entry: vec3 shade(vec2 p)"


def material(text: str, name: str, scale: tuple[float, float]) -> str:
    """`text` (a `vec3 shade(vec2 p)` shader) as a three.js material reading `vUv`."""
    if re.search(r"\bmaterial\b", text):
        raise ValueError(f"{name} already uses the name 'material'")
    body = re.sub(r"\bshade\b", "material", text)
    return (f"// {name} as a three.js ShaderMaterial (scripts/mesh_materials.py): "
            f"p = vUv * scale\nvarying vec2 vUv;\n{body.rstrip()}\n\n"
            "void main() {\n"
            f"    gl_FragColor = vec4(material(vUv * vec2({scale[0]:.1f}, {scale[1]:.1f})), 1.0);\n"
            "}\n")


def corpus_shaders(count: int) -> list[Path]:
    files = [f for f in sorted(CORPUS.glob("*.glsl")) if ENTRY in f.read_text()]
    return files[:count]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--count", type=int, default=20)
    parser.add_argument("--res", type=int, default=96)
    parser.add_argument("--gt-spp", type=int, default=512)
    parser.add_argument("--views", default="train", choices=("train", "validation", "all"))
    parser.add_argument("--scale", default="128,16")
    parser.add_argument("--mesh", default=str(MESH))
    parser.add_argument("--no-verify", dest="verify", action="store_false",
                        help="score the unverified output as ours (`compile --no-verify`)")
    parser.add_argument("--verify-on-mesh", action="store_true",
                        help="verify on the mesh (`compile --geometry MESH`), not the plane")
    parser.add_argument("--only", default="", help="only these shaders (names, comma-separated)")
    parser.add_argument("--out", type=Path)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    sx, sy = (float(x) for x in args.scale.split(","))
    scene = scene_for(args.mesh)
    cache = GroundTruthCache()
    rows = []
    print(f"{'shader':<28} {'valid':>5} {'L2 1spp':>8} {'L2 16spp':>8} {'L2 ours':>8} "
          f"{'all sites':>8} {'ours/1spp':>9} {'s':>5}")
    only = {n for n in args.only.split(",") if n}
    for path in corpus_shaders(args.count):
        name = path.stem
        if only and name not in only:
            continue
        text = material(path.read_text(), name, (sx, sy))
        if args.out:
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / f"{name}.glsl").write_text(text)
        start = time.monotonic()
        program = parse_shader(text, f"{name}.glsl")
        verify = VerifyOptions(geometry=args.mesh if args.verify_on_mesh else "plane")
        verified = verified_compile(program, verify=verify if args.verify else None)
        every_site = verified.unverified.glsl
        found = errors(THREE_FRAGMENT_PRELUDE + verified.glsl)
        found += errors(THREE_FRAGMENT_PRELUDE + every_site)
        original = emit_program(program, EmitOptions(as_kind="shade"))
        scores = {}
        for label, candidate in (("ours", verified.glsl), ("all_sites", every_site)):
            result = evaluate(original, candidate, views=args.views, resolution=args.res,
                              gt_spp=args.gt_spp, scene=scene, cache=cache, progress=False,
                              timing_resolution=None, frames=1)
            scores[label] = result.methods["bandlimited"].l2
        m = result.methods
        row = {"shader": name, "valid": not found, "l2_1spp": m["1spp"].l2,
               "l2_16spp": m["16spp"].l2, "l2_ours": scores["ours"],
               "l2_all_sites": scores["all_sites"], "noise_floor": result.noise_floor,
               "verification": verified.skipped or "ran", "seconds": time.monotonic() - start,
               "errors": [e.text for e in found[:3]]}
        row["pass"] = bool(row["valid"]) and row["l2_ours"] < row["l2_1spp"]
        rows.append(row)
        print(f"{name:<28} {'yes' if row['valid'] else 'NO':>5} {row['l2_1spp']:8.4f} "
              f"{row['l2_16spp']:8.4f} {row['l2_ours']:8.4f} {row['l2_all_sites']:8.4f} "
              f"{row['l2_ours'] / row['l2_1spp']:9.2f} {row['seconds']:5.0f}", flush=True)
    passed = sum(r["pass"] for r in rows)
    print(f"{passed}/{len(rows)} validate and beat 1 spp on {Path(args.mesh).name} "
          f"({args.res}², ground truth {args.gt_spp} jittered samples, {args.views} views)")
    if args.json:
        args.json.write_text(json.dumps({"res": args.res, "gt_spp": args.gt_spp,
                                         "views": args.views, "scale": [sx, sy],
                                         "mesh": args.mesh, "rows": rows}, indent=1))
    return 0 if passed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
