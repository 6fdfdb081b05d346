"""Value structure (issue 14, items 1 and 4): the side table, the exact forms of discontinuous
built-ins on discrete or clamped arguments (`rewrite/discrete.py`), and hashes as data.

The forms are checked twice: their closed forms against numerical expectations over a Gaussian
argument (numpy), and the compiled shaders against a sampled ground truth (real renders). The
reduced cases of issue 13 must compile, unverified, to output no worse than 1 spp.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from bandlimit.analysis.dependence import input_dependence
from bandlimit.analysis.lattice import hash_nodes, hashed_nodes
from bandlimit.analysis.numeric import evaluate as numeric
from bandlimit.analysis.value_structure import Structure, ValueStructure, value_structure
from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.ir import Node, Program
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.render.evaluate import evaluate
from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite.normalize import normalize
from bandlimit.rewrite.sites import find_sites

U, I, P, PL, G = (Structure.UNIFORM, Structure.INTEGER, Structure.PIECEWISE, Structure.PLATEAU,
                  Structure.GENERAL)


def _shader(body: str, prelude: str = "") -> Program:
    return parse_shader(f"{prelude}vec3 shade(vec2 p) {{ return vec3({body}); }}\n", "t.glsl")


def _structure(program: Program) -> ValueStructure:
    return value_structure(program.result, input_dependence(program.result, program.input))


def _value(program: Program) -> Node:
    """The expression under the entry's vec3(...) broadcast."""
    root = program.result
    return root.args[0] if root.op == Op.CONSTRUCT and len(root.args) == 1 else root


@pytest.mark.parametrize("body, kind", [
    ("floor(p.y)", I), ("step(0.5, p.x)", I), ("floor(p.x) + 2.0 * floor(p.y)", I),
    ("mod(floor(p.x) + floor(p.y), 2.0)", I), ("float(p.x > 0.5)", I),
    ("p.x < 0.5 ? 1.0 : 0.0", I), ("1.0 - sign(p.x)", I), ("abs(floor(p.x))", I),
    ("floor(p.x) * 0.5", P), ("sin(floor(p.x))", P), ("p.x < 0.5 ? 0.25 : 0.5", P),
    ("1.0 + 0.0 * p.y", U), ("step(p.x, p.x)", U),
    ("clamp(p.y, 0.0, 1.0)", PL), ("min(p.y, 2.0)", PL), ("2.0 * max(p.x, 0.0) + 1.0", PL),
    ("smoothstep(0.0, 1.0, p.x)", PL),
    ("p.x * p.y", G), ("fract(p.x) + floor(p.y)", G), ("clamp(p.x, 0.0, 1.0) + p.y", G),
    ("sin(clamp(p.x, 0.0, 1.0))", G),
])
def test_side_table_classifies_values(body: str, kind: Structure) -> None:
    program = _shader(body)
    assert _structure(program).of(_value(program)) == kind


HASHES = {
    "sin_dot": "fract(sin(dot(floor(p), vec2(12.9898, 78.233))) * 43758.5453)",
    "sin_dot_small": "fract(sin(dot(floor(p * 4.0), vec2(7.13, 3.31))) * 917.31)",
    "scaled": "fract(floor(p.x * 3.0) * 123.34 + floor(p.y) * 0.371)",
    "hoskins": "h12(floor(p * 5.0))",
    "mod_polynomial": "perm(perm(floor(p.x)) + floor(p.y)) / 307.0",
}
PRELUDE = """float m307(float x) { return x - floor(x * (1.0 / 307.0)) * 307.0; }
float perm(float x) { return m307(((x * 17.0) + 3.0) * x); }
float h12(vec2 q) {
    vec3 p3 = fract(vec3(q.xyx) * 0.1031);
    p3 += dot(p3, p3.yzx + 33.33);
    return fract((p3.x + p3.y) * p3.z);
}
"""


@pytest.mark.parametrize("name", sorted(HASHES))
def test_hashes_are_recognised_whatever_the_constants(name: str) -> None:
    program = _shader(HASHES[name], PRELUDE)
    table = _structure(program)
    value = _value(program)
    floors = [n for n in topological(value) if n.op == Op.CALL and n.attr == "floor"
              and table.of(n.args[0]) == Structure.GENERAL]
    assert floors and set(floors) <= table.cells  # the cell ids: slope 0
    assert table.piecewise(value)
    assert table.hashes & set(topological(value))
    assert not [s for s in find_sites(program.result, program.input, CompileOptions().rewrite)
                if s.node in set(topological(value)) and s.node is not value]  # nothing inside


def test_the_structural_hashes_go_beyond_the_big_multiplier_rule() -> None:
    for name in ("sin_dot_small", "scaled", "mod_polynomial"):
        program = _shader(HASHES[name], PRELUDE)
        assert not hash_nodes(program.result) and not hashed_nodes(program.result) & {
            n for n in topological(program.result) if n.op == Op.CALL and n.attr == "floor"}
        assert _structure(program).hashes


NOISES = {  # value noise over a hash without a big multiplier; Perlin noise over mod289/permute
    "value": """float vnoise(vec2 x) {
    vec2 i = floor(x);
    vec2 f = fract(x);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(h12(i), h12(i + vec2(1.0, 0.0)), u.x),
               mix(h12(i + vec2(0.0, 1.0)), h12(i + vec2(1.0, 1.0)), u.x), u.y);
}
""",
    "perlin": """vec4 m289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 permute4(vec4 x) { return m289(((x * 34.0) + 1.0) * x); }
float vnoise(vec2 P) {
    vec4 Pi = m289(floor(P.xyxy) + vec4(0.0, 0.0, 1.0, 1.0));
    vec4 Pf = fract(P.xyxy) - vec4(0.0, 0.0, 1.0, 1.0);
    vec4 i = permute4(permute4(Pi.xzxz) + Pi.yyww);
    vec4 gx = fract(i * (1.0 / 41.0)) * 2.0 - 1.0;
    vec4 gy = abs(gx) - 0.5;
    gx = gx - floor(gx + 0.5);
    vec4 n = gx * Pf.xzxz + gy * Pf.yyww;
    vec2 t = Pf.xy * Pf.xy * (3.0 - 2.0 * Pf.xy);
    vec2 nx = mix(n.xy, n.zw, t.x);
    return 2.3 * mix(nx.x, nx.y, t.y);
}
""",
}


@pytest.mark.parametrize("name", sorted(NOISES))
def test_noise_over_a_structural_hash_is_one_lattice_noise_site(name: str) -> None:
    program = _shader("0.5 + 0.5 * vnoise(p * 4.0)", PRELUDE + NOISES[name])
    sites = find_sites(program.result, program.input, CompileOptions().rewrite, program.calls)
    assert [s.kind for s in sites] == ["noise"]


# -- the closed forms, against numerical expectations over X ~ N(mu, w²) ------------------------
MUS = np.linspace(-2.3, 3.1, 23)
WIDTHS = (0.05, 0.3, 1.0, 2.5)


def _expect(f: np.ufunc | object, mu: float, w: float) -> float:
    """E[f(X)] by dense quadrature over ±9 w (f may jump: many nodes, no splitting needed)."""
    x = np.linspace(mu - 9 * w, mu + 9 * w, 200001)
    weights = np.exp(-0.5 * ((x - mu) / w) ** 2)
    return float(np.sum(f(x) * weights) / np.sum(weights))  # type: ignore[operator]


@pytest.mark.parametrize("w", WIDTHS)
def test_step_of_a_rounding_is_the_step_of_its_argument(w: float) -> None:
    for e in (-1.5, 0.0, 0.3, 2.0):
        for mu in MUS:
            want = _expect(lambda x, e=e: (np.floor(x) >= e).astype(float), mu, w)
            assert float(cf.step(math.ceil(e), mu, w)) == pytest.approx(want, abs=2e-4)
            want = _expect(lambda x, e=e: (np.ceil(x) >= e).astype(float), mu, w)
            assert float(cf.step(math.ceil(e) - 1, mu, w)) == pytest.approx(want, abs=2e-4)
            want = _expect(lambda x, e=e: (e >= np.floor(x)).astype(float), mu, w)
            assert 1.0 - float(cf.step(math.floor(e) + 1, mu, w)) == pytest.approx(want, abs=2e-4)


@pytest.mark.parametrize("w", WIDTHS)
@pytest.mark.parametrize("lo, hi, period", [(0.0, 1.0, 1.0), (-0.4, 2.2, 1.0), (0.0, 1.0, 0.5),
                                            (0.3, 1.7, 0.25)])
def test_clamped_fract_mod_and_floor_count_the_jumps(lo: float, hi: float, period: float,
                                                     w: float) -> None:
    jumps = [k * period for k in range(math.floor(lo / period) + 1, math.floor(hi / period) + 1)]
    for mu in MUS:
        count = math.floor(lo / period) + sum(float(cf.step(t, mu, w)) for t in jumps)
        clamped = float(cf.clamp(mu, lo, hi, w))
        want_mod = _expect(lambda x: np.mod(np.clip(x, lo, hi), period), mu, w)
        want_floor = _expect(lambda x: np.floor(np.clip(x, lo, hi) / period), mu, w)
        assert clamped - period * count == pytest.approx(want_mod, abs=3e-4)
        assert count == pytest.approx(want_floor, abs=3e-4)


# -- the compiled shaders, against a sampled ground truth ----------------------------------------
REDUCED = {  # issue 13's reduced cases and their kin
    "floor_fract": "fract(floor(p.y))", "const_fract": "fract(1.0 + 0.0 * p.y)",
    "step_fract": "fract(step(0.5, fract(p.y)))", "clamp_fract": "fract(clamp(p.y, 0.0, 1.0))",
    "min_fract": "fract(min(p.y, 2.0))", "clamp_mod": "mod(clamp(p.y, 0.0, 1.0), 0.5)",
    "floor_step": "floor(step(0.5, fract(p.y)))", "step_floor": "step(2.5, floor(p.y))",
    "clamp_floor": "floor(clamp(p.y * 3.0, -1.0, 2.0))", "step_clamp": "step(0.5, clamp(p.y, 0.0, 1.0))",
    "trunc_smoothstep": "trunc(smoothstep(0.0, 0.5, p.x))", "abs_step": "abs(step(5.0, p.x))",
}
# the exact forms, each beside the same function spelled with exact rules only
EXACT = {"clamp_fract": "clamp(p.y, 0.0, 1.0) - step(1.0, p.y)",
         "clamp_mod": "clamp(p.y, 0.0, 1.0) - 0.5 * step(0.5, p.y) - 0.5 * step(1.0, p.y)",
         "floor_step": "step(0.5, fract(p.y))", "step_floor": "step(3.0, p.y)",
         "clamp_floor": "step(0.0, 3.0 * p.y) + step(1.0, 3.0 * p.y) + step(2.0, 3.0 * p.y) - 1.0",
         "step_clamp": "step(0.5, p.y)"}


def _l2s(body: str) -> tuple[float, float, float]:
    """L2 of 1 spp, 16 spp and the unverified compile against a 256-spp ground truth (32²)."""
    program = _shader(body)
    original = emit_program(program, EmitOptions(as_kind="shade"))
    compiled = compile_program(program, CompileOptions(as_shade=True)).glsl
    m = evaluate(original, compiled, resolution=32, gt_spp=256, frames=1, timing_resolution=None,
                 progress=False).methods
    return m["1spp"].l2, m["16spp"].l2, m["bandlimited"].l2


@pytest.mark.parametrize("name", sorted(REDUCED))
def test_reduced_cases_compile_no_worse_than_one_sample(name: str) -> None:
    one, sixteen, compiled = _l2s(REDUCED[name])
    assert compiled <= 1.02 * one + 1e-4, (one, compiled)
    if name in EXACT:  # as good as the exact rules (the footprint's own error) or well under 16 spp
        spelled = _l2s(EXACT[name])[2]
        assert compiled <= max(0.6 * sixteen, 1.05 * spelled) + 2e-4, (sixteen, spelled, compiled)


def test_exact_forms_replace_the_smoothed_composition() -> None:
    for body, helper in (("fract(floor(p.y))", None), ("floor(step(0.5, fract(p.y)))", "pulsetrain"),
                         ("step(2.5, floor(p.y))", "step"), ("fract(clamp(p.y, 0.0, 1.0))", "clamp")):
        glsl = compile_program(_shader(body)).glsl.split("shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {")[1]
        assert "bl_fract(" not in glsl and "bl_floor(" not in glsl, body
        assert helper is None or f"bl_{helper}(" in glsl, body


def test_a_hash_of_cell_ids_keeps_its_cells_sharp() -> None:
    """A random colour per tile: nothing inside the hash is a site, so the tiles keep one colour
    each (the aliased original), where smoothing the cell id and the hash made them flat."""
    body = HASHES["sin_dot_small"]
    one, _, compiled = _l2s(body)
    assert compiled <= 1.02 * one + 1e-4


# `mod(Σ steps + c, 2.0)`: the shapes' exclusive or (`identities._parity`). Before it the mod of
# an integer-valued sum had no form and froze everything under it: the aliased original.
PARITIES = {
    "edges": ("mod(step(0.3, p.x) + step(0.6, p.y), 2.0)", False),
    "signed_odd": ("mod(step(0.3, p.x) - step(0.6, p.y) + 3.0, 2.0)", False),
    "discs": ("mod(step(length(fract(p) - vec2(0.3)), 0.2) + step(length(fract(p) - vec2(0.7)), "
              "0.2) + step(length(fract(p) - vec2(0.5)), 0.3), 2.0)", True),
    "pulses": ("mod(step(0.5, fract(p.x)) + step(0.5, fract(p.y)), 2.0)", True),
}


@pytest.mark.parametrize("name", sorted(PARITIES))
def test_the_parity_of_a_sum_of_steps_is_their_exclusive_or(name: str) -> None:
    body, periodic = PARITIES[name]
    compiled = compile_program(_shader(body))
    assert sum(s.rule == "step" for s in compiled.sites) >= 2
    one, sixteen, ours = _l2s(body)
    assert ours < 0.5 * one, (one, ours)
    # periodic shapes: well under 16 spp; two isolated edges: the footprint's own error
    assert ours < (0.5 if periodic else 1.2) * sixteen, (sixteen, ours)


def test_the_parity_is_the_mod_pointwise() -> None:
    """The exclusive or equals the mod at every point (the rewrite is an identity, not an
    approximation: the odd constant complements it, a subtraction is a sum mod 2)."""
    rng = np.random.default_rng(3)
    pts = rng.uniform(-2.0, 2.0, size=(4000, 2))
    for name in ("signed_odd", "discs"):
        program = _shader(PARITIES[name][0])
        value = _value(program)
        normal, _ = normalize(value)
        assert not any(n.op == Op.CALL and n.attr == "mod" for n in topological(normal))
        a = numeric(value, {program.input: pts})
        b = numeric(normal, {program.input: pts})
        assert np.allclose(a, b), name
