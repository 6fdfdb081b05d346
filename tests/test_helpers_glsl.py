"""Every GLSL helper, rendered on llvmpipe, against its numpy reference (issue 3's acceptance).

All helpers are evaluated in one draw: each image row is one helper, each column one sample
of its arguments, read from an RGBA32F data texture (`texelFetch`, so the values reach the
shader bit-exact). Every pixel evaluates its helper four times, once per type: the float
instantiation on its own sample, and lane `k` of the vec2/vec3/vec4 instantiations, whose
other lanes hold the neighbouring samples, so the componentwise vector code is checked too
(`P` parameters are passed as vectors for vec2/vec4 and as a float for vec3).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import moderngl
import numpy as np
import pytest
from scipy import special

from bandlimit.back.glsl.helper_library import helper_source
from bandlimit.render.context import gl_context
from bandlimit.render.quad import FloatTarget, compile_quad, draw
from bandlimit.rewrite import closed_forms
from bandlimit.rewrite.rules import RULES, Rule

GRID = 1536  # random samples per helper on x ∈ [−20, 20], w ∈ [1e-3, 10] (log-uniform)
CORNER_W = (0.0, 1e-7, 1e3, 1e6)
CORNER_X = (-1e4, -9999.7, -3.25, -1.0, -0.5, -1e-4, 0.0, 1e-4, 0.37, 0.5, 1.0, 2.75, 9999.3,
            1e4, 10000.5, 12.0)
LANES = ("float", "vec2", "vec3", "vec4")


@dataclass(frozen=True)
class Case:
    rule: Rule
    derivative: bool

    @property
    def helper(self) -> str:
        name = self.rule.derivative_helper if self.derivative else self.rule.helper
        assert name is not None
        return name

    @property
    def reference(self) -> Callable[..., np.ndarray]:
        return self.rule.derivative if self.derivative else self.rule.reference


CASES = tuple(Case(r, d) for r in RULES if r.helper for d in (False, True))


def samples(rule: Rule, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(args, corner) : float32 (n, arity + 1) arguments with w last; corner marks corner cases."""
    x = rng.uniform(-20.0, 20.0, GRID)
    # a quarter of the grid sits just beside the integers and half-integers, where the kinks are
    near = rng.random(GRID) < 0.25
    x[near] = np.round(x[near] * 2.0) / 2.0 + rng.normal(0.0, 0.01, near.sum())
    w = 10.0 ** rng.uniform(-3.0, 1.0, GRID)
    cx, cw = np.meshgrid(np.array(CORNER_X), np.array(CORNER_W))
    xs = np.concatenate([x, cx.ravel()])
    ws = np.concatenate([w, cw.ravel()])
    n = len(xs)
    others = np.array(rule.samples, dtype=np.float64).reshape(len(rule.samples), -1)
    pick = others[np.arange(n) % len(others)]
    cols = []
    k = 0
    for i in range(rule.arity):
        if i == rule.smooth_arg:
            cols.append(xs)
        else:
            cols.append(pick[:, k])
            k += 1
    cols.append(ws)
    corner = np.arange(n) >= GRID
    return np.stack(cols, axis=1).astype(np.float32), corner


def _call(case: Case, lane: str) -> str:
    """GLSL for one lane: the helper's result component that belongs to this pixel's sample."""
    arity = case.rule.arity + 1
    comps = "xyzw"[:arity]
    if lane == "float":
        return f"{case.helper}({', '.join('a0.' + c for c in comps)})"
    size = int(lane[-1])
    scalar_param = lane == "vec3"
    args = []
    for i, c in enumerate(comps):
        if scalar_param and i != case.rule.smooth_arg and i < case.rule.arity and _uses_param(case):
            args.append(f"a0.{c}")
        else:
            # lanes: the neighbours first, this sample last
            args.append(f"{lane}({', '.join(f'a{j}.{c}' for j in range(size - 1, -1, -1))})")
    return f"{case.helper}({', '.join(args)}).{'xyzw'[size - 1]}"


def _uses_param(case: Case) -> bool:
    return case.rule.arity > 1


def fragment_source(cases: tuple[Case, ...]) -> str:
    rows = []
    for i, case in enumerate(cases):
        calls = ", ".join(_call(case, lane) for lane in LANES)
        rows.append(f"    {'if' if i == 0 else 'else if'} (row == {i}) r = vec4({calls});")
    helpers = helper_source(sorted({c.helper for c in cases}))
    return ("#version 330\nuniform sampler2D bl_data;\nout vec4 bl_out;\n" + helpers + "\n"
            "void main() {\n"
            "    ivec2 p = ivec2(gl_FragCoord.xy);\n"
            "    int row = p.y;\n"
            "    int n = textureSize(bl_data, 0).x;\n"
            + "".join(f"    vec4 a{j} = texelFetch(bl_data, ivec2((p.x + n - {j}) % n, row), 0);\n"
                      for j in range(4))
            + "    vec4 r = vec4(0.0);\n" + "\n".join(rows) + "\n    bl_out = r;\n}\n")


@dataclass(frozen=True)
class Rendered:
    args: dict[str, np.ndarray]
    corner: dict[str, np.ndarray]
    values: dict[str, np.ndarray]  # (n, 4): the four lanes


CHUNK = 32


@functools.cache
def rendered() -> Rendered:
    rng = np.random.default_rng(3)
    per_rule = {r.name: samples(r, rng) for r in RULES if r.helper}
    n = len(next(iter(per_rule.values()))[0])
    data = np.zeros((len(CASES), n, 4), np.float32)
    for i, case in enumerate(CASES):
        args, _ = per_rule[case.rule.name]
        data[i, :, : args.shape[1]] = args
    # Drawn in chunks: one program with all 82 cases gave wrong bl_powp/bl_sqrt values on
    # llvmpipe (426 off at x = 1e4), while every program of up to 78 of them, or of the two
    # alone, is right; not diagnosed further (issue 14's note).
    out = np.concatenate([draw_with_data(fragment_source(CASES[k:k + CHUNK]), data[k:k + CHUNK])
                          for k in range(0, len(CASES), CHUNK)])
    return Rendered(
        {c.helper: per_rule[c.rule.name][0] for c in CASES},
        {c.helper: per_rule[c.rule.name][1] for c in CASES},
        {c.helper: out[i].astype(np.float64) for i, c in enumerate(CASES)},
    )


def draw_with_data(source: str, data: np.ndarray) -> np.ndarray:
    """One full-screen draw of `source` over an image the size of `data` (rows, cols, 4),
    with `data` bound as the float texture `bl_data`; returns the float32 image."""
    ctx = gl_context()
    rows, cols = data.shape[:2]
    tex = ctx.texture((cols, rows), 4, data=np.ascontiguousarray(data, np.float32).tobytes(), dtype="f4")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    out = ctx.texture((cols, rows), 4, dtype="f4")
    target = FloatTarget(ctx.framebuffer(color_attachments=[out]), cols, rows)
    tex.use(0)
    draw(compile_quad(source), target, {"bl_data": 0})
    return target.read()


def _has_jumps(r: Rule) -> bool:
    y = np.linspace(-3.0, 3.0, 600001)
    vals = [r.original(*[y if i == r.smooth_arg else s[i - (i > r.smooth_arg)] for i in range(r.arity)])
            for s in r.samples]
    return any(np.abs(np.diff(v)).max() > 0.05 for v in vals)


def tolerance(case: Case, args: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """1e-4, relative where |ref| > 1; a derivative of a jumping original is held to 1e-4 of
    its natural size ~1/w (the peak of a smoothed step's slope)."""
    scale = np.maximum(1.0, np.abs(ref))
    if case.derivative and _has_jumps(case.rule):
        scale = np.maximum(scale, 1.0 / np.maximum(args[:, -1].astype(np.float64), 1e-3))
    return 1e-4 * scale


def _reference(case: Case, args: np.ndarray) -> np.ndarray:
    a = args.astype(np.float64)
    # bl_exp caps its width (bl_exp.glsl says why); the rule's reference is the exact convolution
    reference = closed_forms.exp_capped if case.rule.name == "exp" else case.reference
    with np.errstate(all="ignore"):
        return reference(*[a[:, i] for i in range(a.shape[1])])


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.helper)
def test_helper_matches_reference_on_the_grid(case: Case) -> None:
    r = rendered()
    args, corner = r.args[case.helper], r.corner[case.helper]
    ref = _reference(case, args)[~corner, None]
    got = r.values[case.helper][~corner]
    err = np.abs(got - ref)
    bad = err > tolerance(case, args[~corner], ref[:, 0])[:, None]
    assert not bad.any(), (
        f"{case.helper}: {bad.sum()} misses, worst {err.max():.3g} at args "
        f"{args[~corner][np.argmax(err.max(axis=1))]} (lanes {', '.join(LANES)})")


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.helper)
def test_helper_corner_cases(case: Case) -> None:
    """w = 0, 1e-7, 1e3, 1e6 and |x| up to 1e4: finite everywhere; the reference (the original
    for w → 0, the local mean for w → ∞) wherever float32 can hold it."""
    r = rendered()
    args, corner = r.args[case.helper][r.corner[case.helper]], r.corner[case.helper]
    got = r.values[case.helper][corner]
    assert np.isfinite(got).all(), f"{case.helper}: NaN/Inf at {args[~np.isfinite(got).all(axis=1)][:4]}"
    ref = _reference(case, args)
    holdable = np.isfinite(ref) & (np.abs(ref) < 1e30)
    if case.rule.name == "exp":
        holdable &= (args[:, 0] + 0.5 * np.minimum(args[:, -1].astype(np.float64), 2.0) ** 2) < 80.0
    w = args[:, -1].astype(np.float64)
    if case.derivative:
        holdable &= w > 1.0  # f̂' of w → 0 is a Dirac comb: only its finiteness is meaningful
    err = np.abs(got - ref[:, None])[holdable]
    tol = tolerance(case, args[holdable], ref[holdable])[:, None]
    assert (err <= tol).all(), f"{case.helper}: worst {err.max():.3g} at {args[holdable][np.argmax(err.max(axis=1))]}"
    # and the limits themselves, for the values: w → 0 is the original away from its jumps
    if not case.derivative:
        small = w <= 1e-7
        cols = [args[small, i].astype(np.float64) for i in range(case.rule.arity)]
        orig = case.rule.original(*cols)
        cols_l = [c - 1e-3 * (i == case.rule.smooth_arg) for i, c in enumerate(cols)]
        cols_r = [c + 1e-3 * (i == case.rule.smooth_arg) for i, c in enumerate(cols)]
        with np.errstate(all="ignore"):
            smooth = np.abs(case.rule.original(*cols_l) - case.rule.original(*cols_r)) < 0.01 * np.maximum(1.0, np.abs(orig))
        smooth &= np.isfinite(orig) & (np.abs(orig) < 1e30)
        lim = np.abs(got[small][smooth] - orig[smooth, None])
        assert (lim <= 1e-4 * np.maximum(1.0, np.abs(orig[smooth, None]))).all()


def test_erf_is_float32_accurate_on_all_reals() -> None:
    x = np.concatenate([np.linspace(-12.0, 12.0, 8001), np.geomspace(1e-30, 1e30, 500),
                        -np.geomspace(1e-30, 1e30, 500), [0.0, 3.4e38, -3.4e38]]).astype(np.float32)
    data = np.zeros((1, len(x), 4), np.float32)
    data[0, :, 0] = x
    src = ("#version 330\nuniform sampler2D bl_data;\nout vec4 bl_out;\n"
           + helper_source(["bl_erf", "bl_erfc", "bl_normcdf"])
           + "void main() {\n    float x = texelFetch(bl_data, ivec2(gl_FragCoord.xy), 0).x;\n"
           "    bl_out = vec4(bl_erf(x), bl_erfc(x), bl_normcdf(x), bl_erf(vec4(x)).w);\n}\n")
    out = draw_with_data(src, data)[0].astype(np.float64)
    xd = x.astype(np.float64)
    assert np.isfinite(out).all()
    assert np.abs(out[:, 0] - special.erf(xd)).max() <= 2e-6
    assert np.abs(out[:, 3] - special.erf(xd)).max() <= 2e-6
    assert np.abs(out[:, 2] - special.ndtr(xd)).max() <= 1e-6
    # erfc keeps relative accuracy in its tail (the kinks of abs, min, max rely on it)
    tail = (xd > 0.0) & (xd < 9.0)
    assert (np.abs(out[tail, 1] / special.erfc(xd[tail]) - 1.0)).max() <= 2e-5


def test_cdf_and_tail_are_absolutely_accurate() -> None:
    """bl_cdf and bl_normtail (one exp, Abramowitz–Stegun 26.2.17) to 3e-7 in float32."""
    x = np.linspace(-12.0, 12.0, 200000).astype(np.float32).reshape(-1, 1000)
    data = np.zeros((*x.shape, 4), np.float32)
    data[..., 0] = x
    src = ("#version 330\nuniform sampler2D bl_data;\nout vec4 bl_out;\n"
           + helper_source(["bl_cdf", "bl_normtail"])
           + "void main() {\n    float x = texelFetch(bl_data, ivec2(gl_FragCoord.xy), 0).x;\n"
           "    bl_out = vec4(bl_cdf(x), bl_normtail(abs(x)), bl_cdf(vec3(x)).z, 0.0);\n}\n")
    out = draw_with_data(src, data).reshape(-1, 4).astype(np.float64)
    xd = x.ravel().astype(np.float64)
    assert np.abs(out[:, 0] - special.ndtr(xd)).max() <= 3e-7
    assert np.abs(out[:, 2] - special.ndtr(xd)).max() <= 3e-7
    assert np.abs(out[:, 1] - special.ndtr(-np.abs(xd))).max() <= 3e-7
