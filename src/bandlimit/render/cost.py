"""The static cost model: SPIR-V instruction counts of a shader, without rendering.

Frame times on llvmpipe carry a fixed per-pixel cost that hides what a shader itself costs
(issue 15), so cost is also measured statically. A shade-form text (`shade(vec2 p)` or compiled
`shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)`) is wrapped in a fragment shader whose `p`, `dpdx`,
`dpdy` are inputs — nothing about them is known, so nothing is constant-folded away — and whose
result goes to a storage buffer; `glslangValidator -V` compiles it, `spirv-opt -O
--loop-unroll -O` optimises it (every `for` loop carries `[[unroll]]`, so each one with a
constant trip count is unrolled), and `render.spirv.weigh` counts the instructions of the optimised
function bodies on the heaviest path. Three programs per shader:

- `original`: the shader at one sample, `shade(p)`;
- `supersampled`: the supersampling loop of `samples` (16) Gaussian samples, the baseline's
  offsets, each sample at `p + o.x dpdx + o.y dpdy`, averaged — written out unrolled and
  counted, not multiplied, so work that does not depend on `p` is shared as a compiler
  shares it;
- `ours`: the band-limited output's `shade_bl(p, dpdx, dpdy)`, as emitted: a helper whose two
  regimes are two `if`s and a `mix` counts both (both run for a thread group that straddles
  the switch).

docs/measurement.md ("Static cost") defines what counts.
"""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
import tempfile
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from bandlimit.defaults import BASELINE_SEED, BASELINE_SPP
from bandlimit.defaults import RESOLUTION as SCENE_RESOLUTION
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.render.spirv import Weight, weigh
from bandlimit.render.wrapper import _VERSION_RE, implicit_declarations
from bandlimit.sources import entry_inputs, entry_kind

SINK = "blc_sink"  # the wrapper's result variable; every wrapper name starts with blc_
OPTIMISE = ("-O", "--loop-unroll", "-O")  # unrolling needs the SSA form -O makes first
_HEAD = """#version 450
#extension GL_EXT_control_flow_attributes : require
layout(location = 0) in {p} blc_p;
layout(location = 1) in {p} blc_dpdx;
layout(location = 2) in {p} blc_dpdy;
{held}layout(std430, set = 7, binding = 0) buffer blc_result {{ {t} blc_value; }} blc_sink;
"""
_INPUT_TYPES = frozenset({"float", "vec2", "vec3", "vec4"})
_FOR = re.compile(r"\bfor\s*\(")
_RETURN_TYPE = {"shade": re.compile(r"\b(float|vec2|vec3|vec4)\s+shade\s*\("),
                "shade_bl": re.compile(r"\b(float|vec2|vec3|vec4)\s+shade_bl\s*\(\s*(?:highp\s+)?"
                                       r"(?:float|vec2|vec3|vec4)\s+\w+\s*,")}


@dataclass(frozen=True)
class ShaderCost:
    """One program's counts (`render.spirv`): heaviest path, transcendentals, static size."""

    ops: int
    transcendentals: int
    total: int
    unbounded_loops: int = 0  # > 0: a loop's trip count was unreadable; `ops` is a lower bound

    @staticmethod
    def of(weight: Weight) -> ShaderCost:
        return ShaderCost(weight.ops, weight.transcendentals, weight.total,
                          weight.unbounded_loops)


@dataclass(frozen=True)
class CostReport:
    """The original, its supersampling loop and (if given) the band-limited output."""

    original: ShaderCost
    supersampled: ShaderCost
    ours: ShaderCost | None
    samples: int = BASELINE_SPP

    def ratio(self, baseline: str = "supersampled") -> float | None:
        """ours / baseline in heaviest-path instructions."""
        base: ShaderCost = getattr(self, baseline)
        if self.ours is None or base.ops == 0:
            return None
        return self.ours.ops / base.ops

    def to_json(self) -> dict[str, Any]:
        return {"original": asdict(self.original), f"{self.samples}spp": asdict(self.supersampled),
                "ours": asdict(self.ours) if self.ours else None,
                "ours_over_original": self.ratio("original"),
                f"ours_over_{self.samples}spp": self.ratio("supersampled")}


def tool_path(name: str) -> str:
    """The path of a tool the model runs; a diagnostic where it is not installed."""
    path = shutil.which(name)
    if path is None:
        raise BandlimitError([Diagnostic(
            f"{name} not found: the static cost model needs it", path="<cost>",
            hint="on Debian: apt-get install spirv-tools glslang-tools")])
    return path


def unrolled(source: str) -> str:
    """`source` with `[[unroll]]` before every `for` loop: spirv-opt unrolls the loops so
    marked whose trip count is constant. (The front end unrolls the user's loops and the
    helpers write theirs as `for`; any other loop is weighed by its trip count, `spirv`.)"""
    return _FOR.sub(lambda m: "[[unroll]] " + m.group(0), source)


def _offsets(samples: int) -> list[tuple[float, float]]:
    """The baseline's Gaussian offsets in pixels: the first set of its sample table."""
    from bandlimit.render.sampling import Sampling, sample_table

    table = sample_table(Sampling("gaussian", samples, BASELINE_SEED))[0]
    return [(float(x), float(y)) for x, y in table[:, :2].tolist()]


def _main(kind: str, t: str, samples: int, held: str) -> str:
    """`held`: the held inputs' arguments after the coordinate (", blc_held0, ..." or "")."""
    if kind == "shade_bl":
        return ("void main() { blc_sink.blc_value = "
                f"shade_bl(blc_p, blc_dpdx, blc_dpdy{held}); }}\n")
    if samples == 1:
        return f"void main() {{ blc_sink.blc_value = shade(blc_p{held}); }}\n"
    # The sample loop written out: what unrolling it makes, also where spirv-opt could not
    # unroll it (a helper inside keeping a loop with a `break` of its own).
    calls = "".join(f"    blc_sum += shade(blc_p + {x:.9g} * blc_dpdx + {y:.9g} * blc_dpdy"
                    f"{held});\n" for x, y in _offsets(samples))
    return (f"void main() {{\n    {t} blc_sum = {t}(0.0);\n{calls}"
            f"    blc_sink.blc_value = blc_sum / {float(samples)!r};\n}}\n")


def cost_program(source: str, samples: int = 1) -> str:
    """The fragment shader whose SPIR-V is counted: `source` (shade form) wrapped, its entry
    point called once (`samples` = 1) or in the supersampling loop (shade form only)."""
    user = _VERSION_RE.sub("", source)  # the wrapper's own #version comes first
    kind = entry_kind(user)
    params = entry_inputs(user)
    # the coordinate (a vec2 p, a vec3 point, a drop-in's spatial varying), its two
    # derivatives for shade_bl, then the held inputs (docs/frontend.md, "Per-pixel inputs"),
    # each an input of the counted fragment shader
    held = params[3:] if kind == "shade_bl" else params[1:]
    types = [params[0].type, *(h.type for h in held)] if params else []
    if not params or any(t not in _INPUT_TYPES for t in types):
        raise BandlimitError([Diagnostic(
            "the static cost model takes shaders over float or vector inputs; this one's "
            f"entry reads ({', '.join(i.type for i in params)})", path="<cost>")])
    m = _RETURN_TYPE[kind].search(user)
    if m is None:
        raise BandlimitError([Diagnostic(f"no {kind}(vec2 p ...) returning float or a vector",
                                         path="<cost>")])
    if kind == "shade_bl" and samples != 1:
        raise ValueError("a band-limited shader is costed at one sample")
    t = m.group(1)
    declared = "".join(f"layout(location = {3 + k}) in {h.type} blc_held{k};\n"
                       for k, h in enumerate(held))
    args = "".join(f", blc_held{k}" for k in range(len(held)))
    return (_HEAD.format(t=t, p=params[0].type, held=declared) + implicit_declarations(user)
            + "#define main blc_user_main\n" + "#line 1 0\n" + unrolled(user)
            + "\n#undef main\n#line 1 1\n" + _main(kind, t, samples, args))


def _run(args: list[str], what: str) -> str:
    try:
        proc = subprocess.run(args, capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        raise BandlimitError([Diagnostic(f"{what} took over 600 s", path="<cost>")]) from None
    if proc.returncode != 0:
        lines = [line for line in (proc.stdout + proc.stderr).splitlines()
                 if "error" in line.lower()][:5]
        raise BandlimitError([Diagnostic(f"{what} failed: " + "; ".join(lines or ["no message"]),
                                         path="<cost>")])
    return proc.stdout


def spirv_text(program: str) -> str:
    """`program` compiled for Vulkan (loose uniforms into the default block: `-R`), optimised,
    disassembled with raw ids."""
    with tempfile.TemporaryDirectory(prefix="bandlimit-cost-") as tmp:
        frag, raw, opt = (Path(tmp) / name for name in ("cost.frag", "raw.spv", "opt.spv"))
        frag.write_text(program, encoding="utf-8")
        _run([tool_path("glslangValidator"), "-V", "-R", "--amb", "--aml", "-o", str(raw),
              str(frag)], "glslangValidator")
        _run([tool_path("spirv-opt"), *OPTIMISE, str(raw), "-o", str(opt)], "spirv-opt")
        return _run([tool_path("spirv-dis"), "--raw-id", "--no-header", str(opt)], "spirv-dis")


@functools.lru_cache(maxsize=256)
def shader_cost(source: str, samples: int = 1) -> ShaderCost:
    """The counts of one shade-form text at `samples` samples per pixel."""
    return ShaderCost.of(weigh(spirv_text(cost_program(source, samples)), SINK))


def cost_report(original: str, ours: str | None = None,
                samples: int = BASELINE_SPP) -> CostReport:
    """`original` (shade form) at one and at `samples` samples, and `ours` (compiled)."""
    return CostReport(shader_cost(original), shader_cost(original, samples),
                      shader_cost(ours) if ours is not None else None, samples)


@dataclass(frozen=True)
class DynamicCost:
    """The mean over a set of pixels of the ops (and transcendentals) on the path each takes
    (`spirv_eval`), and how many distinct paths they take."""

    ops: float
    transcendentals: float
    paths: int
    pixels: int


FAR_ROWS = 0.5  # the far views: the upper half of the rows of every training view


def far_inputs(rows: float = FAR_ROWS, stride: int = 4, scale: float = 1.0) -> dict[str, Any]:
    """`p`, `dpdx`, `dpdy` (the wrapper's inputs) at every `stride`-th pixel of the upper
    `rows` of the rows of each training view (`render.scene`): the minified far half, where
    octaves fade. `scale` multiplies all three (a screen-space shader's `p` is in pixels of
    the renderer's fixed screen, `render.wrapper`)."""
    import numpy as np

    from bandlimit.render.scene import SCENE, pixel_centres

    n = SCENE.resolution
    sx, sy = pixel_centres(n, n)
    keep = (sy > n * (1.0 - rows))[::stride, ::stride]
    sx, sy = sx[::stride, ::stride][keep], sy[::stride, ::stride][keep]
    ps, jx, jy = [], [], []
    for view in SCENE.views("train"):
        ps.append(view.plane_points(sx, sy, n, n))
        jac = view.jacobian(sx, sy, n, n)
        jx.append(jac[..., :, 0])
        jy.append(jac[..., :, 1])
    return {"blc_p": scale * np.concatenate(ps), "blc_dpdx": scale * np.concatenate(jx),
            "blc_dpdy": scale * np.concatenate(jy)}


def still_uniforms(source: str) -> dict[str, object]:
    """The uniforms the renderer sets on its own in a still frame (Shadertoy's and glslCanvas'
    inputs, the screen of a screen-space shader as their resolution): what a far-view
    condition may read besides the footprint."""
    from bandlimit.shadertoy import still_frame
    from bandlimit.sources import SCREEN_RESOLUTION, screen_space

    n = SCREEN_RESOLUTION if screen_space(source) else float(SCENE_RESOLUTION)
    values: dict[str, object] = dict(still_frame(int(n), int(n)))
    values.update(u_resolution=(n, n, 1.0), u_time=0.0, u_mouse=(0.0, 0.0, 0.0, 0.0))
    return values


@functools.lru_cache(maxsize=64)
def dynamic_cost(source: str) -> DynamicCost:
    """The mean path cost of the band-limited text `source` over the far views' pixels
    (`far_inputs`): each pixel's branches resolved at its own `p`, `dpdx`, `dpdy`."""
    from bandlimit.render.spirv_eval import taken_paths
    from bandlimit.sources import SCREEN_RESOLUTION, screen_space

    text = spirv_text(cost_program(source))
    inputs = far_inputs(scale=SCREEN_RESOLUTION if screen_space(source) else 1.0)
    patterns = taken_paths(text, inputs, still_uniforms(source))
    pixels = sum(n for _, n in patterns)
    weights = [(weigh(text, SINK, taken), n) for taken, n in patterns]
    return DynamicCost(sum(w.ops * n for w, n in weights) / pixels,
                       sum(w.transcendentals * n for w, n in weights) / pixels,
                       len(patterns), pixels)


def method_costs(original: str, sources: Mapping[str, str],
                 samples: Mapping[str, int]) -> dict[str, ShaderCost]:
    """A bench's costs: each method of `samples` is the original at that many samples per
    pixel, each of `sources` a band-limited text. A method the model cannot count (a tool
    missing, a text it cannot compile) is left out, so a bench never stops for its cost."""
    jobs = {**{m: (original, n) for m, n in samples.items()},
            **{m: (text, 1) for m, text in sources.items()}}
    costs = {}
    for method, (text, n) in jobs.items():
        try:
            costs[method] = shader_cost(text, n)
        except BandlimitError:
            continue
    return costs
