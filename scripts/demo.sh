#!/usr/bin/env bash
# The main job on the built-in example, the paper's checkerboard (Listing 2): check it,
# round-trip it through the IR, band-limit it, and validate the output.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${BANDLIMIT_DEMO_OUT:-out/demo}
mkdir -p "$out"
bandlimit check checker2 --emit "$out/checker2_roundtrip.glsl"
bandlimit compile checker2 -o "$out/checker2_bl.glsl"
echo "demo: outputs in $out/"
