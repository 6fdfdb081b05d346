"""The fused helpers (value and slope from one call, the periodic pulse pair) against the numpy
references of the helpers they fuse, on the grid and the float32 corner cases of
`test_helpers_glsl`, and the fusion pass on the built-in shaders."""

from __future__ import annotations

import functools
import re

import numpy as np
import pytest

from bandlimit.back.glsl.helper_library import helper_files, helper_source
from bandlimit.compiler import compile_shader
from bandlimit.rewrite.fusion import VALUE_SLOPE
from bandlimit.rewrite.periodic_forms import pulsetrain
from bandlimit.rewrite.rules import RULES
from bandlimit.shaders import builtin_path
from test_helpers_glsl import Case, _reference, draw_with_data, samples, tolerance

RULE = {r.name: r for r in RULES}
FUSED = tuple(sorted(VALUE_SLOPE.items()))  # (value helper, fused helper)


@functools.cache
def _evaluated(value: str, fused: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(args, corner, out): out[:, 0:2] the fused call, out[:, 2:4] the two plain helpers."""
    rule = RULE[value.removeprefix("bl_")]
    args, corner = samples(rule, np.random.default_rng(11))
    data = np.zeros((1, len(args), 4), np.float32)
    data[0, :, : args.shape[1]] = args
    call = ", ".join("a." + c for c in "xyzw"[: args.shape[1]])
    src = ("#version 330\nuniform sampler2D bl_data;\nout vec4 bl_out;\n"
           + helper_source([fused, value, f"{value}_dx"])
           + "void main() {\n    vec4 a = texelFetch(bl_data, ivec2(gl_FragCoord.xy), 0);\n"
           f"    bl_out = vec4({fused}({call}), {value}({call}), {value}_dx({call}));\n}}\n")
    return args, corner, draw_with_data(src, data)[0].astype(np.float64)


@pytest.mark.parametrize(("value", "fused"), FUSED)
def test_fused_value_and_slope_match_the_references(value: str, fused: str) -> None:
    args, corner, out = _evaluated(value, fused)
    rule = RULE[value.removeprefix("bl_")]
    for lane, derivative in ((0, False), (1, True)):
        case = Case(rule, derivative)
        ref = _reference(case, args)
        keep = ~corner if not derivative else ~corner | (args[:, -1] > 1.0)
        err = np.abs(out[keep, lane] - ref[keep])
        assert (err <= tolerance(case, args[keep], ref[keep])).all(), (
            f"{fused}[{lane}]: worst {err.max():.3g} at {args[keep][np.argmax(err)]}")
    bad = ~np.isfinite(out).all(axis=1)
    assert not bad.any(), f"{fused}: non-finite at {args[bad][:4]}"


@pytest.mark.parametrize(("value", "fused"), FUSED)
def test_fused_equals_the_plain_helpers(value: str, fused: str) -> None:
    """The same formulas as the separate calls: equal to float32 rounding (relative to the
    slope's natural size 1/w)."""
    args, _, out = _evaluated(value, fused)
    scale = np.maximum(1.0, np.abs(out[:, 2:4]))
    assert (np.abs(out[:, 0:2] - out[:, 2:4]) <= 1e-5 * scale).all()


def test_pulsetrain_pair_is_a_difference_of_two_pulse_trains() -> None:
    rng = np.random.default_rng(5)
    n = 2048
    x = np.concatenate([rng.uniform(-20.0, 20.0, n - 64), [1e4, -1e4, 9999.3, 0.0] * 16])
    w = np.concatenate([10.0 ** rng.uniform(-3.0, 1.0, n - 64), [0.0, 1e-7, 1e3, 1e6] * 16])
    a = rng.choice([0.0, 0.25, 0.5, 0.9], n)
    b = rng.choice([0.1, 0.75, 1.0], n)
    data = np.zeros((1, n, 4), np.float32)
    data[0] = np.stack([x, a, b, w], axis=1)
    src = ("#version 330\nuniform sampler2D bl_data;\nout vec4 bl_out;\n"
           + helper_source(["bl_pulsetrain_pair"])
           + "void main() {\n    vec4 a = texelFetch(bl_data, ivec2(gl_FragCoord.xy), 0);\n"
           "    bl_out = vec4(bl_pulsetrain_pair(a.x, a.y, a.z, a.w),\n"
           "                  bl_pulsetrain_pair(vec4(a.x), vec4(a.y), vec4(a.z), vec4(a.w)).w,\n"
           "                  bl_pulsetrain_pair(vec2(a.x), a.y, a.z, vec2(a.w)).y, 0.0);\n}\n")
    out = draw_with_data(src, data)[0].astype(np.float64)
    d = data[0].astype(np.float64)
    ref = pulsetrain(d[:, 0], d[:, 1], d[:, 3]) - pulsetrain(d[:, 0], d[:, 2], d[:, 3])
    assert np.isfinite(out).all()
    assert np.abs(out[:, :3] - ref[:, None]).max() <= 1e-4


def test_split_helpers_take_one_branch_on_a_float() -> None:
    """A float footprint is in one regime: the float instantiation returns one regime's value,
    the vector ones mix only where the components straddle the switch."""
    for name in ("bl_fract", "bl_comb", "bl_pulsetrain", "bl_pulsetrain_dx"):
        text = helper_files()[name].instantiate("float", "float", keep_comments=False)
        assert text.count("if (") == 1 and "mix(" not in text, name
        vec = helper_files()[name].instantiate("vec2", "vec2", keep_comments=False)
        assert "//" not in vec and ("mix(" in vec or "bl_fract(" in vec or "bl_comb(" in vec)


def _shade_bl(name: str) -> str:
    path = builtin_path(name)
    assert path is not None
    glsl = compile_shader(path.read_text(encoding="utf-8"), str(path)).glsl
    return glsl[glsl.index("shade_bl(vec2 p, vec2 dpdx"):]


def test_pulse_is_one_pulse_train() -> None:
    # `step(0.25, f) - step(0.75, f)`: the normalisation (rewrite/normalize.py) makes it one
    # shifted pulse train before the rewrite, so the pair fusion has nothing left to merge
    body = _shade_bl("pulse")
    calls = re.findall(r"\bbl_pulsetrain(?:_pair)?\(", body)
    assert len(calls) == 1, body
    assert "[site 1]" in body  # the site keeps its note


def test_covariance_slopes_come_from_the_value_call() -> None:
    for name, fused, calls in (("checker2", "bl_pulsetrain_vd", 2), ("checker1", "bl_floor_vd", 4)):
        body = _shade_bl(name)
        assert len(re.findall(rf"\b{fused}\(", body)) == calls, name
        assert "_dx(" not in body, name


def test_a_step_without_footprint_is_the_plain_step() -> None:
    body = _shade_bl("circles2")
    assert re.search(r"bl_step\([^;]*, 0\.0\)", body) is None
    assert re.search(r"\bstep\(top", body) is not None
