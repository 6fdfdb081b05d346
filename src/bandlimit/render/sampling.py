"""Pixel sampling: 1 sample at the centre, N Gaussian samples, N stratified Gaussian samples.

Every supersampled pixel value is `Σ w_i f(s + o_i) / Σ w_i` with offsets `o_i` in pixels
(σ = 1 px by default). The offsets form a table of *sets* of (x, y, weight, 0); a draw loops
over a slice of it held in a uniform block, so one draw takes many samples and a long render
is a few additive (blended) draws into one float32 target with a single readback at the end.
Alpha accumulates Σ w, so weights need no normalization on the GPU (every estimator here
weights its samples equally; the weights keep weighted ones possible).

Decorrelation. Every pixel of a 2×2 quad uses the same set, rotated by an angle that, with the
set's row, is a hash of (quad, seed). Offsets shared by every pixel would repeat the same
sampling error across the image, and on periodic patterns that error is itself a pattern
(moiré) that biases comparisons. A uniformly random rotation of an isotropic Gaussian sample
set is again an i.i.d. Gaussian set, so each pixel's estimate is exactly as good as with
independent samples, while the error no longer repeats. Keeping the set constant over a quad
(not per pixel) keeps hardware derivatives meaningful inside the loop: `dFdx` of a sample's
value is a one-pixel difference at the same offset, so `texture()` picks the LOD it would at
one sample per pixel (as hardware MSAA does) and shaders that use `fwidth` still work.

Coverage. On an object (`View.geometry` other than the plane) a sample whose ray misses adds
nothing, not even its weight, so the accumulated alpha is the covered weight: a render is
then (height, width, 4), colour composited over black and alpha the covered fraction of the
pixel's samples (`metrics` scores only the pixels a reference covers fully). The plane is
never missed and its renders stay (height, width, 3).

Motion blur. With `Sampling.shutter` T > 0 every sample also has a time: the table's fourth
column holds an offset in [−T/2, T/2] and the shader's time uniform (`time_uniform`) becomes a
private global set to `t0 + offset` before each sample (`wrapper.time_sampled`), t0 the value
the uniform is given (0 by default). The offsets are stratified in time — one per stratum of
[−T/2, T/2] divided into `count` equal parts, jittered, in random order against the spatial
offsets (a Latin hypercube in (x, y, t)) — an unbiased estimate of the pixel kernel × the
shutter's *box*, the shutter a real camera has. The spatial offsets are those without a shutter.
"""

from __future__ import annotations

import copy
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Literal, cast

import moderngl
import numpy as np
from scipy.special import ndtri

from bandlimit.defaults import RESOLUTION, SIGMA
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.inputs import TIME_UNIFORMS
from bandlimit.render.context import gl_context
from bandlimit.render.geometry import COVERED_SAMPLE, MESH_MAIN
from bandlimit.render.mesh import MeshTargets, draw_sample, mesh_targets, set_projection
from bandlimit.render.quad import FloatTarget, UniformValue, draw, float_target
from bandlimit.render.scene import GeometryName, View, is_mesh
from bandlimit.render.wrapper import WrappedProgram, wrap
from bandlimit.shadertoy import INPUTS
from bandlimit.sources import declared_uniforms

SamplingKind = Literal["center", "gaussian", "stratified"]

_KIND_IDS = {"center": 0, "gaussian": 1, "stratified": 2}
MAX_SAMPLES_PER_DRAW = 128  # 8M shader calls per 256² draw: ~0.1 s on llvmpipe, ms on a GPU


@dataclass(frozen=True)
class Sampling:
    """How a pixel is sampled; `key()` is part of every cache key."""

    kind: SamplingKind = "center"
    count: int = 1
    seed: int = 0
    sigma: float = SIGMA  # the Gaussian pixel kernel's standard deviation, in pixels
    shutter: float = 0.0  # motion blur: samples over [t0 − T/2, t0 + T/2] of the time uniform

    def __post_init__(self) -> None:
        if not (math.isfinite(self.shutter) and self.shutter >= 0.0):
            raise ValueError(f"the shutter interval must be finite and >= 0, not {self.shutter}")
        if self.shutter and self.kind == "center":
            raise ValueError("one sample at the pixel centre takes no time samples (a shutter "
                             "needs gaussian or stratified sampling)")
        if self.kind not in _KIND_IDS:
            raise ValueError(f"unknown sampling kind {self.kind!r}")
        if self.count < 1 or (self.kind == "center" and self.count != 1):
            raise ValueError(f"{self.kind} sampling cannot take {self.count} samples")
        if not self.sigma > 0:
            raise ValueError(f"the pixel kernel's sigma must be positive, not {self.sigma}")
        if self.kind == "stratified" and math.isqrt(self.count) ** 2 != self.count:
            raise ValueError(f"stratified sampling needs a square sample count, not {self.count}")

    def key(self) -> str:
        # without a shutter the key is what it was before shutters existed (caches stay valid)
        shutter = f":shutter={self.shutter!r}" if self.shutter else ""
        return f"{self.kind}:{self.count}:{self.seed}:{self.sigma!r}{shutter}"

    @property
    def sets(self) -> int:
        """Rows of distinct offset sets: many for small counts (so quads differ in more than
        the rotation), one or two for ground truths."""
        return max(1, min(64, 4096 // self.count))


def _rng(sampling: Sampling, salt: int = 0) -> np.random.Generator:
    entropy = [_KIND_IDS[sampling.kind], sampling.count, sampling.seed, salt]
    return np.random.default_rng(np.random.SeedSequence(entropy))


def sample_table(sampling: Sampling) -> np.ndarray:
    """Offsets and weights, shape (sets, count, 4) float32: (dx, dy, weight, 0) in pixels."""
    rng, n, sets = _rng(sampling), sampling.count, sampling.sets
    table = np.zeros((sets, n, 4), dtype=np.float64)
    if sampling.kind == "center":
        table[..., 2] = 1.0
    elif sampling.kind == "gaussian":
        table[..., :2] = rng.standard_normal((sets, n, 2)) * sampling.sigma
        table[..., 2] = 1.0
    else:
        # One jittered sample per cell of an m×m grid in the unit square, warped per axis by
        # the inverse normal CDF: m² strata of equal Gaussian mass, equal weights. (Gaussian
        # weights on a jittered grid over the ±3σ box waste samples on the tails: an effective
        # 5.8 of 16, and measured worse than 16 i.i.d. samples on checker2 and circles1.)
        m = math.isqrt(n)
        cells = np.stack(np.meshgrid(np.arange(m), np.arange(m), indexing="ij"), -1).reshape(n, 2)
        u = (cells[None] + rng.random((sets, n, 2))) / m
        table[..., :2] = ndtri(np.clip(u, 1e-12, 1.0 - 1e-12)) * sampling.sigma
        table[..., 2] = 1.0
    if sampling.shutter:  # drawn after the spatial offsets, which therefore stay as they were
        table[..., 3] = time_offsets(rng, sets, n, sampling.shutter)
    return table.astype(np.float32)


def time_offsets(rng: np.random.Generator, sets: int, n: int, shutter: float) -> np.ndarray:
    """(sets, n) offsets in [−T/2, T/2]: one jittered sample per 1/n of the shutter, in random
    order per set (so no spatial offset is tied to a time)."""
    strata = np.argsort(rng.random((sets, n)), axis=1)
    return ((strata + rng.random((sets, n))) / n - 0.5) * shutter


def time_uniform(source: str) -> str | None:
    """The time uniform `source` reads (declared, or Shadertoy's implicit `iTime`): the first
    of `TIME_UNIFORMS` that it names, or None."""
    declared = declared_uniforms(source)
    for name in TIME_UNIFORMS:
        if (name in declared or name in INPUTS) and re.search(rf"\b{name}\b", source):
            return name
    return None


def total_weight(table: np.ndarray) -> float:
    """The weight every pixel's samples add up to (each pixel draws one set of `table`)."""
    sums = table[..., 2].astype(np.float64).sum(axis=1)
    if not np.allclose(sums, sums[0], rtol=1e-6):
        raise ValueError("coverage needs sample sets of equal total weight")
    return float(sums[0])


def hash_salt(sampling: Sampling) -> int:
    """The 32-bit seed of the per-quad rotation hash."""
    return int(_rng(sampling, salt=1).integers(0, 2**32))


CENTER_MAIN = """
void main() { blr_color = vec4(blr_eval(gl_FragCoord.xy), 1.0); }
"""
# on an object: what blr_sample(d) (`geometry.COVERED_SAMPLE`) gives, misses included
COVERED_CENTER_MAIN = COVERED_SAMPLE + """
void main() { blr_color = blr_sample(blr_ray(gl_FragCoord.xy)); }
"""

SAMPLES_DECLS = """layout(std140) uniform blr_samples { vec4 blr_table[BLR_CAPACITY]; };
uniform int blr_count;
uniform int blr_sets;
uniform uint blr_salt;
"""

SAMPLES_MAIN = """
uint blr_hash(uint x) {  // an integer mixer (xorshift-multiply), full avalanche
    x ^= x >> 16; x *= 0x7feb352du;
    x ^= x >> 15; x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

void main() {
    uvec2 quad = uvec2(gl_FragCoord.xy) >> 1u;
    uint h = blr_hash(quad.x ^ blr_hash(quad.y ^ blr_salt));
    float angle = float(h >> 8u) * (6.28318530717958648 / 16777216.0);
    int base = int(blr_hash(h ^ 0x9e3779b9u) % uint(blr_sets)) * blr_count;
    float c = cos(angle), s = sin(angle);
    // the ray through gl_FragCoord + rot * o is d0 + o.x * ax + o.y * ay (d is affine in s)
    vec3 d0 = blr_ray(gl_FragCoord.xy);
    vec3 ax = c * blr_dirdx + s * blr_dirdy;
    vec3 ay = c * blr_dirdy - s * blr_dirdx;
    vec4 acc = vec4(0.0);
    for (int i = 0; i < blr_count; ++i) {
        vec4 o = blr_table[base + i];
        acc += o.z * vec4(blr_eval_ray(d0 + o.x * ax + o.y * ay), 1.0);
    }
    blr_color = acc;
}
"""
COVERED_SAMPLES_MAIN = COVERED_SAMPLE + SAMPLES_MAIN.replace(
    "vec4(blr_eval_ray(d0 + o.x * ax + o.y * ay), 1.0)", "blr_sample(d0 + o.x * ax + o.y * ay)")


def main_text(kind: str, geometry: GeometryName, timed: bool = False) -> str:
    """The `main` of a centre-sampled (`kind` "center") or sample-set program on `geometry`;
    `timed`: each sample sets the shader's clock to `blr_t0 + o.w` first (a shutter)."""
    if geometry == "plane":
        text = CENTER_MAIN if kind == "center" else SAMPLES_MAIN
    elif is_mesh(geometry):  # one sample per draw, whatever the kind (`MeshFrame`)
        if timed:
            raise BandlimitError([Diagnostic(
                "a shutter is not drawn on a mesh yet (its samples are one draw each)",
                path="<render>", hint="drop --shutter, or use an analytic --geometry")])
        return MESH_MAIN
    else:
        text = COVERED_CENTER_MAIN if kind == "center" else COVERED_SAMPLES_MAIN
    if not timed:
        return text
    fetch = "vec4 o = blr_table[base + i];"
    return text.replace(fetch, fetch + "\n        blr_time = blr_t0 + o.w;")


@dataclass
class Frame:
    """Everything to render one view with one sampling; `run()` reissues it (for timing too)."""

    program: WrappedProgram
    target: FloatTarget
    view: View
    uniforms: dict[str, UniformValue]  # the user's values and the sampling's
    chunks: list[tuple[int, bytes]]  # per draw: samples, and their (sets, samples) table slice
    table: moderngl.Buffer | None  # the uniform block the slices are written to
    # an object's renders: every pixel's total sample weight (alpha is the covered part)
    total_weight: float | None = None

    def run(self, on_chunk: Callable[[int], None] | None = None) -> None:
        """Bind this frame's state, clear, and issue every draw (no readback)."""
        self.program.bind(self.view, self.target.width, self.target.height, self.uniforms)
        self.target.fbo.clear(0.0, 0.0, 0.0, 0.0)
        for count, data in self.chunks:
            if self.table is not None:
                self.table.write(data)
                self.table.bind_to_uniform_block(0)
            draw(self.program.quad, self.target, {"blr_count": count}, blend_add=True)
            if on_chunk:
                on_chunk(count)

    def read(self) -> np.ndarray:
        """The weighted mean colour: (height, width, 3) float32, row 0 at the bottom; on an
        object (height, width, 4), colour over black and alpha the coverage."""
        acc = self.target.read()
        if self.total_weight is not None:
            return (acc / np.float32(self.total_weight)).astype(np.float32)
        return (acc[..., :3] / acc[..., 3:4]).astype(np.float32)


@dataclass
class MeshFrame(Frame):
    """A mesh's frame: one draw per sample, the whole projection jittered by its offset (the
    same offset for every pixel: rasterisation cannot give pixels their own), each drawn
    depth-tested into a scratch target and added to the accumulation target (`render/mesh.py`).
    `offsets` is (samples, 3): x, y in pixels and the weight."""

    offsets: np.ndarray = field(default_factory=lambda: np.zeros((1, 3), np.float32))
    scratch: MeshTargets | None = None

    def run(self, on_chunk: Callable[[int], None] | None = None) -> None:
        assert self.scratch is not None
        quad, width, height = self.program.quad, self.target.width, self.target.height
        self.program.bind(self.view, width, height, self.uniforms)
        self.target.fbo.clear(0.0, 0.0, 0.0, 0.0)
        for ox, oy, weight in self.offsets.tolist():
            set_projection(quad, self.view, width, height, (ox, oy))
            quad.set_uniforms({"blr_jitter": (ox, oy), "blr_weight": weight})
            draw_sample(quad, self.scratch, self.target)
            if on_chunk:
                on_chunk(1)


def active_arrays(program: WrappedProgram, uniforms: Mapping[str, UniformValue]
                  ) -> dict[str, UniformValue]:
    """`uniforms` with each array value cut to the elements the compiled program keeps: drivers
    drop unused trailing elements of a uniform array (`float a[6]` read only at [0..3] is
    active as `a[4]`), and writing the whole array would then be refused."""
    fitted = dict(uniforms)
    for name, value in uniforms.items():
        if isinstance(value, np.ndarray) and name in program.quad.program:
            member = program.quad.program[name]
            if not isinstance(member, moderngl.Uniform):
                continue
            size = int(member.array_length) * int(member.dimension)
            if value.size > size:
                fitted[name] = np.ascontiguousarray(value).reshape(-1)[:size]
    return fitted


class Renderer:
    """Renders one shader in shade form (`shade` or `shade_bl`) at one resolution.

    Programs compile once (one for the centre sample, one for sample sets). Each draw of a
    supersampled frame writes its slice of the sample table (every set's samples
    `first..first+n`) to one uniform block. Uniform values override Shadertoy's defaults
    (iResolution = (W, H, 1), iTime = 0, iMouse = 0, ...); textures map sampler names to
    RGBA images. `uniforms` is read at every `frame()`, so assigning new values to it between
    renders (a search changing site switches) costs nothing and never recompiles.
    """

    def __init__(self, source: str, resolution: int | tuple[int, int] = RESOLUTION, *,
                 uniforms: Mapping[str, UniformValue] | None = None,
                 textures: Mapping[str, np.ndarray] | None = None,
                 ctx: moderngl.Context | None = None) -> None:
        self.source = source
        self.width, self.height = ((resolution, resolution) if isinstance(resolution, int)
                                   else resolution)
        self.uniforms = dict(uniforms or {})
        self.textures = dict(textures or {})
        self._ctx = ctx or gl_context()
        # vec4 entries of the uniform block: GL guarantees 16 KiB (1024), most devices 64 KiB
        self.capacity = min(4096, int(self._ctx.info["GL_MAX_UNIFORM_BLOCK_SIZE"]) // 16)
        self._programs: dict[tuple[str, GeometryName, str | None], WrappedProgram] = {}
        self._tables: dict[Sampling, np.ndarray] = {}
        self._target: FloatTarget | None = None
        self._block: moderngl.Buffer | None = None
        self._scratch: MeshTargets | None = None  # a mesh's per-sample target

    def resized(self, resolution: int | tuple[int, int]) -> Renderer:
        """The same shader at another size, sharing the compiled programs (already compiled or
        compiled later, by either): no second GL compile. Uniforms are shared too."""
        other = copy.copy(self)
        other.width, other.height = ((resolution, resolution) if isinstance(resolution, int)
                                     else resolution)
        other._target, other._block, other._scratch = None, None, None
        return other

    def _program(self, kind: str, geometry: GeometryName = "plane",
                 clock: str | None = None) -> WrappedProgram:
        """The program of one sampling kind on one geometry, the time uniform `clock` set per
        sample when given (compiled on first use)."""
        if is_mesh(geometry):  # one program: a mesh samples by draws, not in a loop (`MeshFrame`)
            kind = "center"
        if (kind, geometry, clock) not in self._programs:
            decls = ("" if kind == "center"
                     else SAMPLES_DECLS.replace("BLR_CAPACITY", str(self.capacity)))
            program = wrap(self.source, main_text(kind, geometry, clock is not None), decls,
                           self.textures, ctx=self._ctx, geometry=geometry, clock=clock)
            if kind != "center":
                # the stubs' union of member kinds: blr_samples is the sample block
                cast(moderngl.UniformBlock, program.quad.program["blr_samples"]).binding = 0
            self._programs[kind, geometry, clock] = program
        return self._programs[kind, geometry, clock]

    def clock(self, sampling: Sampling) -> str | None:
        """The time uniform a sampling with a shutter sets per sample (None without one); a
        shader that reads none cannot be motion-blurred (a clear error, not a still frame)."""
        if not sampling.shutter:
            return None
        name = time_uniform(self.source)
        if name is None:
            raise BandlimitError([Diagnostic(
                "the shader reads no time uniform, so a shutter has no motion to sample",
                path="--shutter",
                hint=f"a time uniform is a float named {', '.join(TIME_UNIFORMS)}")])
        return name

    def frame(self, view: View, sampling: Sampling = Sampling(),
              samples_per_draw: int = MAX_SAMPLES_PER_DRAW) -> Frame:
        clock = self.clock(sampling)
        program = self._program("center" if sampling.kind == "center" else "samples",
                                view.geometry, clock)
        if self._target is None:
            self._target = float_target(self.width, self.height, self._ctx)
        user = active_arrays(program, self.uniforms)
        covered = view.geometry != "plane"
        if is_mesh(view.geometry):
            return self._mesh_frame(program, view, sampling, user)
        if sampling.kind == "center":
            return Frame(program, self._target, view, user, [(1, b"")], None,
                         1.0 if covered else None)
        table = self._tables.get(sampling)
        if table is None:
            table = self._tables[sampling] = sample_table(sampling)
        if self._block is None:
            self._block = self._ctx.buffer(reserve=16 * self.capacity)
        step = max(1, min(samples_per_draw, self.capacity // sampling.sets))
        chunks = [(min(step, sampling.count - i),
                   np.ascontiguousarray(table[:, i:i + step]).tobytes())
                  for i in range(0, sampling.count, step)]
        uniforms = {**user, "blr_sets": sampling.sets, "blr_salt": hash_salt(sampling)}
        if clock is not None:  # the shutter opens about the time the clock is given
            start = self.uniforms.get(clock, 0.0)  # every clock stands at 0 in a still frame
            uniforms["blr_t0"] = float(start) if isinstance(start, (int, float)) else 0.0
        return Frame(program, self._target, view, uniforms, chunks, self._block,
                     total_weight(table) if covered else None)

    def _mesh_frame(self, program: WrappedProgram, view: View, sampling: Sampling,
                    user: dict[str, UniformValue]) -> MeshFrame:
        """The sampling's first offset set, one draw per offset (a mesh has no per-quad sets)."""
        assert self._target is not None
        if self._scratch is None:
            self._scratch = mesh_targets(self.width, self.height, self._ctx)
        if sampling.kind == "center":
            offsets = np.array([[0.0, 0.0, 1.0]], np.float32)
        else:
            table = self._tables.get(sampling)
            if table is None:
                table = self._tables[sampling] = sample_table(sampling)
            offsets = np.ascontiguousarray(table[0, :, :3])
        return MeshFrame(program, self._target, view, user, [(1, b"")] * len(offsets), None,
                         float(offsets[:, 2].astype(np.float64).sum()), offsets, self._scratch)

    def render(self, view: View, sampling: Sampling = Sampling(),
               on_chunk: Callable[[int], None] | None = None) -> np.ndarray:
        """One view: (height, width, 3) float32 RGB, row 0 at the bottom (OpenGL's order)."""
        frame = self.frame(view, sampling)
        frame.run(on_chunk)
        return frame.read()
