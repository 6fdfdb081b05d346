"""Rendering and measurement (DESIGN §4): moderngl on EGL, llvmpipe or a hardware GPU.

- `context`, `quad`: the one GL context; full-screen draws into float32 targets.
- `scene`: the textured plane and its ten views (`SCENE`), one definition for everything;
  `scene_for(geometry)` the orbit views of the sphere, hyperboloid and torus.
- `geometry`: each surface's GLSL: intersection, uv/position/normal and their derivatives.
- `wrapper`: shade-form GLSL (`shade(p)` or `shade_bl(p, dpdx, dpdy)`) into a fragment
  program that computes p, and dpdx/dpdy analytically, per screen position.
- `sampling`: 1 spp, N Gaussian, N stratified samples per pixel (`Renderer`, `Sampling`).
- `groundtruth`: references (`defaults.GROUND_TRUTH_SPP` samples), cached on disk.
- `metrics`, `images`, `timing`: L2/PSNR/noise floor, PNGs and heat maps, frame times.
- `evaluate`: the whole protocol (`evaluate(original, candidate) -> EvalResult`).
- `webgl`: the same programs and sample tables in GLSL ES 3.00 for the viewer.
- `derivatives`: the dFdx agreement check.
- `cost`, `spirv`: the static cost model — SPIR-V instructions on the heaviest path of the
  original, its 16-sample loop and the band-limited output (`bandlimit cost`), no rendering.

The renderer draws GLSL text; `bandlimit.sources` turns shader files into it (DESIGN §2:
the renderer never parses a shader).
"""
