"""Hashes, lattice noise and its calibration: what is never a site, which calls are noise, the
numpy evaluator behind the calibration, and the attenuated form."""

from __future__ import annotations

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.analysis.footprint import JacobianFootprint, ScreenInputs
from bandlimit.analysis.lattice import (
    calibrate, cell_indices, hash_nodes, hashed_nodes, interior, lattice_noises,
)
from bandlimit.analysis.numeric import Unsupported, evaluate
from bandlimit.compiler import compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.ir.node import topological
from bandlimit.render.quad import render_fragment
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.sites import find_sites
from bandlimit.shaders import builtin_path

VALUE_NOISE = """
float hash(vec2 c) { return fract(sin(dot(c, vec2(127.1, 311.7))) * 43758.5453); }
float vnoise(vec2 q) {
    vec2 i = floor(q);
    vec2 f = fract(q);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}
vec3 shade(vec2 p) {
    float n = 0.5 * vnoise(p * 2.0) + 0.25 * vnoise(p * 4.0 + 3.0);
    return vec3(n + 0.1 * step(0.5, fract(p.x)));
}
"""


def _varies(program):  # type: ignore[no-untyped-def]
    from bandlimit.analysis.dependence import input_dependence

    deps = input_dependence(program.result, program.input)
    return lambda n: bool(deps[n])


def test_hashes_and_what_feeds_them() -> None:
    program = parse_shader(VALUE_NOISE)
    hashes = hash_nodes(program.result)
    assert len(hashes) == 8 and all(h.attr == "fract" for h in hashes)
    hashed = hashed_nodes(program.result)
    floors = [n for n in topological(program.result) if n.op == "call" and n.attr == "floor"]
    assert floors and all(f in hashed for f in floors)
    assert cell_indices(program.result) == frozenset(floors)
    # the stripe's fract is a pattern, not a hash, and feeds none
    stripe = [n for n in topological(program.result) if n.op == "call" and n.attr == "fract"
              and n.args[0].op == "swizzle"]
    assert stripe and stripe[0] not in hashes and stripe[0] not in hashed


def test_noise_calls_are_sites_and_their_insides_are_not() -> None:
    program = parse_shader(VALUE_NOISE)
    found = lattice_noises(program.result, program.input, program.calls, _varies(program))
    assert [f.function for f in found] == ["vnoise", "vnoise"]
    sites = find_sites(program.result, program.input, RewriteOptions(), program.calls)
    assert sorted(s.rule for s in sites) == ["fract", "noise", "noise", "step"]
    inside = interior(program.result, [f.node for f in found])
    assert not {s.node for s in sites} & inside
    # without noise sites, everything inside that does not feed a hash is a site again
    plain = find_sites(program.result, program.input, RewriteOptions(noise=False), program.calls)
    assert len(plain) > len(sites) and not any(s.rule == "noise" for s in plain)
    assert not any(s.node in hashed_nodes(program.result) for s in plain)
    # the paper's configuration knows nothing of hashes: floor under the hash is a site there
    paper = find_sites(program.result, program.input,
                       RewriteOptions(footprint="paper", noise=False, hashes=False), program.calls)
    assert any(s.rule == "floor" for s in paper)


def test_cells_have_no_slope_but_the_point_inside_does() -> None:
    program = parse_shader("""
vec3 shade(vec2 p) {
    vec2 c = floor(p);
    vec2 centre = c + fract(sin(vec2(dot(c, vec2(1.3, 7.1)), dot(c, vec2(5.9, 2.3)))) * 43758.5453);
    return vec3(step(length(p - centre), 0.4));
}""")
    screen = ScreenInputs.for_input(program.input)
    cells = cell_indices(program.result)
    diff = next(n for n in topological(program.result) if n.op == "sub" and n.args[0] is program.input)
    envelope = JacobianFootprint(screen)
    gx, _ = envelope.gradient(diff)  # floor's envelope slope 1 cancels p's: dpdx + (-dpdx)
    assert gx is not None and gx.op == "add" and gx.args[1].op == "neg" and gx.args[1].args[0] is gx.args[0]
    lattice = JacobianFootprint(screen, cells=cells)
    assert lattice.gradient(diff) == (screen.dpdx, screen.dpdy)


def test_calibration_of_value_and_gradient_noise() -> None:
    program = parse_shader(VALUE_NOISE)
    value = lattice_noises(program.result, program.input, program.calls, _varies(program))[0]
    stats = calibrate(value, 0.0)
    assert stats.measured and stats.mean[0] == pytest.approx(0.5, abs=0.01)
    assert 0.3 < stats.frequency < 0.45 and 0.1 < stats.std < 0.25
    path = builtin_path("perlin")
    assert path is not None
    perlin = parse_shader(path.read_text(), str(path))
    octave = lattice_noises(perlin.result, perlin.input, perlin.calls, _varies(perlin))[0]
    stats = calibrate(octave, 99.0)
    assert stats.measured and abs(stats.mean[0]) < 0.01 and 0.5 < stats.frequency < 0.75


def test_uncalibratable_noise_falls_back() -> None:
    program = parse_shader("uniform float seed;\n" + VALUE_NOISE.replace("127.1", "(127.1 + seed)"))
    noise = lattice_noises(program.result, program.input, program.calls, _varies(program))[0]
    stats = calibrate(noise, 0.25)
    assert not stats.measured and stats.mean == (0.25,) and stats.std == float("inf")


def test_numeric_evaluator_matches_the_gpu_on_a_table_noise() -> None:
    """perlin's permutation-table noise is integer-exact: numpy and llvmpipe agree."""
    path = builtin_path("perlin")
    assert path is not None
    program = parse_shader(path.read_text(), str(path))
    octave = lattice_noises(program.result, program.input, program.calls, _varies(program))[0]
    n = 24
    xy = (np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="xy"), -1).reshape(-1, 2) + 0.5) / 3.0 - 4.0
    coords = np.asarray(xy, dtype=np.float32)
    want = evaluate(octave.node, {octave.lattice: coords})[:, 0]
    text = path.read_text().split("vec3 shade(vec2 p)")[0]
    fragment = ("#version 330\nout vec4 o;\n" + text + "void main() {\n"
                "    vec2 q = (floor(gl_FragCoord.xy) + 0.5) / 3.0 - 4.0;\n    o = vec4(pnoise(q));\n}\n")
    got = render_fragment(fragment, n, n)[..., 0].reshape(-1)
    np.testing.assert_allclose(got, want, atol=1e-5)


def test_numeric_evaluator_refuses_unbound_inputs() -> None:
    p = ir.input_("p", ir.VEC2)
    with pytest.raises(Unsupported):
        evaluate(ir.call("sin", [ir.swizzle(p, (0,))]), {ir.uniform("u", ir.FLOAT): np.zeros((3, 1))})


def test_attenuated_noise_fades_to_its_mean() -> None:
    program = parse_shader(VALUE_NOISE)
    result = compile_program(program)
    body = result.glsl.split("shade_bl(vec2 p, vec2 dpdx")[1]
    assert body.count("band-limited noise") == 2 and "exp(" in body
    # the mean the calibration measured is in the output (0.5 within sampling error)
    assert any(f"{m:.2f}"[:4] in body for m in (0.49, 0.50, 0.51))
