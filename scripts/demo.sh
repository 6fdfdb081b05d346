#!/usr/bin/env bash
# The main job on the built-in example, the paper's checkerboard (Listing 2): check it,
# round-trip it through the IR, band-limit it, measure it against ground truth and
# supersampling, and end with the HTML report and the live WebGL2 viewer page.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${BANDLIMIT_DEMO_OUT:-out/demo}
mkdir -p "$out"
bandlimit check checker2 --emit "$out/checker2_roundtrip.glsl"
bandlimit compile checker2 -o "$out/checker2_bl.glsl"
bandlimit eval checker2 "$out/checker2_bl.glsl" --results "$out/checker2_results"
bandlimit report "$out/checker2_results" -o "$out/checker2_report.html"
bandlimit view checker2 --tuned "$out/checker2_bl.glsl" -o "$out/checker2_view.html"
echo "demo: outputs in $out/ (open checker2_report.html and checker2_view.html in a browser)"
