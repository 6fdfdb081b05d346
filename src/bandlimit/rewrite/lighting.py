"""Lighting terms band-limited through the footprint of the normal (issue 16, item 2).

A material lit through its normal, `n = normalize(vNormal)`, has two kinds of terms that the
componentwise rules get wrong:

- the Blinn–Phong lobe `pow(max(dot(n, h), 0.0), k)` (or `clamp(dot(n, h), 0.0, 1.0)` as its
  base): its argument's linearised footprint vanishes at the highlight's centre, where
  `dot(n, h)` is stationary, so a highlight narrower than a pixel stays aliased. Its form is the
  expectation over the normals inside the pixel, `N' = normalize(n + δ)` with δ Gaussian in the
  tangent plane of covariance Σ = σ²(a aᵀ + b bᵀ), a and b the screen derivatives of n: a
  widened lobe, `det(I + kΣ)^{-1/2} · max(dot(n, h), 0)^{k·q}` (`bl_specular`;
  docs/builtins.md, "Lighting", derives q and checks it against sampling);
- Phong's lobe `pow(max(dot(reflect(i, n), v), 0.0), k)` (a uniform unit `i`, usually `-l`):
  the same form over the reflected direction R, whose spread is the normal's mapped through
  dR = −2((dn·i)n + (n·i)dn) (about twice the normal's);
- the Lambert ramp `max(dot(n, l), 0.0)` (or `clamp(dot(n, l), 0.0, 1.0)` for a unit l):
  smoothed as the max rule does, with the width of `dot(n, l)` (σ·√((a·l)² + (b·l)²), capped
  at |l|/√2, the spread of a random direction's component), and its argument shrunk by the
  second-order mean of a perturbed unit vector, E[N'·l] = (n·l)(1 − tr Σ / 2).

Unlike a Gabor or noise site, a lighting site does not stand for what it is made of: the sites
that build the normal (a bump map's `sin`, `cos` and products) stay candidates, so the mean
normal is the band-limited one (Toksvig's averaged normal: a bump pattern many times smaller
than the pixel flattens to the base normal) and the lobe widens by the slopes that remain. Only
the ramp inside a lobe, which the lobe's form replaces, is no candidate of its own. On a
bump-mapped sphere keeping them took L2 from 0.0184 to 0.0062 (docs/builtins.md, "Lighting").

`h`, `l` and `k` must be uniform over the image (constants or uniforms) and `n` a `normalize`
of something that varies; a lobe whose half-vector varies with the input (a position-dependent
view vector) is left to the general rules.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Literal

import numpy as np

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.lattice import interior
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext

Varies = Callable[[Node], bool]
LightKind = Literal["specular", "lambert"]
SPECULAR_HELPER = "bl_specular"


@dataclass(frozen=True, slots=True)
class LightTerm:
    """A matched lighting term: its kind, the unit normal `n`, the direction it is dotted with
    (`h` or `l`; Phong's `v`), the ramp `max(dot(n, ·), 0)` (or the clamp), the lobe's exponent
    and, for Phong's lobe `dot(reflect(i, n), v)`, the incident direction `i`."""

    kind: LightKind
    normal: Node
    towards: Node
    ramp: Node
    exponent: Node | None = None
    incident: Node | None = None


def _is_unit(t: Node) -> bool:
    """A unit vector by construction: `normalize(…)`, its negation, or a unit constant."""
    if t.op == Op.NEG:
        return _is_unit(t.args[0])
    if t.op == Op.CONST and t.type.is_vector:
        return abs(sum(float(x) ** 2 for x in t.attr) - 1.0) < 1e-6
    return t.op == Op.CALL and t.attr == "normalize"


def _unit_normal(n: Node, varies: Varies) -> bool:
    return n.op == Op.CALL and n.attr == "normalize" and n.type == ir.VEC3 and varies(n)


Dotted = tuple[Node, Node, "Node | None"]


def _dotted(d: Node, varies: Varies) -> Dotted | None:
    """(n, t, None) for `dot(n, t)` or `dot(t, n)` with n a varying unit normal and t uniform;
    (n, t, i) for `dot(reflect(i, n), t)` with a uniform unit `i` (Phong)."""
    if d.op != Op.CALL or d.attr != "dot" or d.args[0].type != ir.VEC3:
        return None
    a0, a1 = d.args
    for n, t in ((a0, a1), (a1, a0)):
        if varies(t):
            continue
        if _unit_normal(n, varies):
            return n, t, None
        if n.op == Op.CALL and n.attr == "reflect" and _unit_normal(n.args[1], varies) \
                and not varies(n.args[0]) and _is_unit(n.args[0]):
            return n.args[1], t, n.args[0]
    return None


def _ramp(m: Node, varies: Varies, clamp: bool) -> Dotted | None:
    """(n, t) for `max(dot(n, t), 0)`, `max(0, dot(n, t))` and, with `clamp`,
    `clamp(dot(n, t), 0, 1)`."""
    if m.op != Op.CALL or m.type != ir.FLOAT:
        return None
    if m.attr == "max" and len(m.args) == 2:
        b0, b1 = m.args
        for d, zero in ((b0, b1), (b1, b0)):
            if ir.splat_value(zero) == 0.0:
                return _dotted(d, varies)
    if clamp and m.attr == "clamp" and len(m.args) == 3 and ir.splat_value(m.args[1]) == 0.0 \
            and ir.splat_value(m.args[2]) == 1.0:
        return _dotted(m.args[0], varies)
    return None


def _exponent(k: Node, varies: Varies) -> bool:
    """A lobe's exponent: a float uniform over the image, positive where it is a constant."""
    if k.type != ir.FLOAT or varies(k):
        return False
    value = ir.splat_value(k)
    return value is None or value > 0.0


def light_terms(root: Node, varies: Varies) -> dict[Node, LightTerm]:
    """Every lobe `pow(ramp, k)` and every Lambert ramp (`max(dot(n, l), 0)`) under `root`."""
    out: dict[Node, LightTerm] = {}
    for n in topological(root):
        if n.op != Op.CALL or n.type != ir.FLOAT:
            continue
        if n.attr == "pow" and _exponent(n.args[1], varies):
            found = _ramp(n.args[0], varies, clamp=True)
            if found is not None:
                normal, towards, incident = found
                out[n] = LightTerm("specular", normal, towards, n.args[0], n.args[1], incident)
                continue
        # clamp(dot(n, l), 0, 1) is max(dot(n, l), 0) for a unit l (N'·l ≤ 1 everywhere)
        found = _ramp(n, varies, clamp=True)
        if found is not None and found[2] is None and (n.attr == "max" or _is_unit(found[1])):
            out[n] = LightTerm("lambert", found[0], found[1], n)
    # a ramp read only by its lobe is the lobe's, not a site of its own
    inside = lobe_ramps(root, out)
    return {n: t for n, t in out.items() if t.kind == "specular" or n not in inside}


def lobe_ramps(root: Node, terms: Mapping[Node, LightTerm]) -> frozenset[Node]:
    """The ramps that only their lobes read: a site there (the max rule's) would be dead."""
    inside = interior(root, [n for n, t in terms.items() if t.kind == "specular"])
    return frozenset(t.ramp for t in terms.values() if t.kind == "specular" and t.ramp in inside)


@dataclass(frozen=True, slots=True)
class _Spread:
    """The normal's covariance Σ = σ²(a aᵀ + b bᵀ) in its tangent plane, as the GLSL of
    σ·a and σ·b (None: no slope along that axis)."""

    a: Node | None
    b: Node | None

    def trace(self) -> Node:
        terms = [ir.call("dot", [v, v]) for v in (self.a, self.b) if v is not None]
        return terms[0] if len(terms) == 1 else ir.add(terms[0], terms[1])

    def along(self, r: Node) -> Node:
        """rᵀΣr."""
        terms = [ir.mul(d, d) for d in (ir.call("dot", [v, r]) for v in (self.a, self.b)
                                         if v is not None)]
        return terms[0] if len(terms) == 1 else ir.add(terms[0], terms[1])

    def determinant(self) -> Node:
        """det Σ on the tangent plane: the Gram determinant |a|²|b|² − (a·b)²."""
        if self.a is None or self.b is None:
            return ir.fconst(0.0)
        aa, bb = ir.call("dot", [self.a, self.a]), ir.call("dot", [self.b, self.b])
        ab = ir.call("dot", [self.a, self.b])
        return ir.sub(ir.mul(aa, bb), ir.mul(ab, ab))


def _reflected(i: Node, n: Node, spread: _Spread) -> tuple[Node, _Spread]:
    """R = reflect(i, n) = i − 2(n·i)n and its spread: dR = −2((dn·i)n + (n·i)dn), tangent to
    R (a reflection keeps |R| = |i| = 1)."""
    ni = ir.call("dot", [n, i])
    two = ir.fconst(-2.0)

    def d(v: Node | None) -> Node | None:
        if v is None:
            return None
        return ir.mul(two, ir.add(ir.mul(n, ir.call("dot", [v, i])), ir.mul(v, ni)))
    return ir.call("reflect", [i, n]), _Spread(d(spread.a), d(spread.b))


def _spread(ctx: RewriteContext, site: Site, normal: Node) -> _Spread | None:
    dx, dy = ctx.slopes(normal)
    if dx is None and dy is None:
        return None
    scale = ir.mul(ir.fconst(ctx.options.sigma), ctx.switches.coefficient(site))
    if scale.op == Op.CONST and scale.attr == (1.0,):  # σ = 1 and no coefficient: as it is
        return _Spread(dx, dy)
    return _Spread(*(ir.mul(d, scale) if d is not None else None for d in (dx, dy)))


_HALF_SQRT2 = 0.7071067811865476


def light_form(ctx: RewriteContext, site: Site, term: LightTerm) -> Node:
    """The band-limited value of a lighting site (module docstring)."""
    n, t = ctx.rewritten(term.normal), ctx.rewritten(term.towards)
    spread = _spread(ctx, site, n)
    plain = Node(term.ramp.op, term.ramp.type, tuple(ctx.rewritten(a) for a in term.ramp.args),
                 term.ramp.attr)
    if term.kind == "lambert":
        if spread is None:
            return plain
        c = ir.call("dot", [n, t])
        shrink = ir.call("max", [ir.sub(ir.fconst(1.0), ir.mul(ir.fconst(0.5), spread.trace())),
                                 ir.fconst(0.0)])
        # N'·l stays within ±|l|: past the spread of a uniformly random direction's component
        # (|l|/√2) the linearised width would grow without bound
        cap = ir.fconst(_HALF_SQRT2) if _is_unit(term.towards) else ir.mul(
            ir.fconst(_HALF_SQRT2), ir.call("length", [t]))
        width = ir.call("min", [ir.call("sqrt", [spread.along(t)]), cap])
        return ctx.helper("max", ir.FLOAT, [ir.mul(c, shrink), ir.fconst(0.0)], width,
                          ir.mul(c, shrink))
    assert term.exponent is not None
    k = ctx.rewritten(term.exponent)
    if spread is None:
        return ir.call("pow", [plain, k])
    if term.incident is not None:  # Phong: the lobe of R = reflect(i, n) about v
        n, spread = _reflected(ctx.rewritten(term.incident), n, spread)
    unit = _is_unit(term.towards)
    if not unit:  # E[(N'·H)^k] = |H|^k·E[(N'·ĥ)^k]: the lobe of ĥ (n·ĥ ≤ 1), scaled
        t = ir.call("normalize", [t])
        plain = ir.call("max", [ir.call("dot", [n, t]), ir.fconst(0.0)])
    # r: h's direction in n's tangent plane (unnormalised; the helper divides by |r|²)
    r = ir.sub(t, ir.mul(n, ir.call("dot", [n, t])))
    value = ir.helper(SPECULAR_HELPER, ir.FLOAT,
                      [plain, k, spread.trace(), spread.along(r), ir.call("dot", [r, r]),
                       spread.determinant()])
    if unit:
        return value
    return ir.mul(value, ir.call("pow", [ir.call("length", [ctx.rewritten(term.towards)]), k]))


# -- numpy references (tests, docs) ------------------------------------------------------------
def specular_reference(c: np.ndarray, k: np.ndarray | float, trace: np.ndarray,
                       along: np.ndarray, rr: np.ndarray, det: np.ndarray) -> np.ndarray:
    """`bl_specular` in float64: det(I + kΣ)^{-1/2}·max(c, 0)^{k·q},
    q = (1 + k(tr Σ − r̂ᵀΣr̂)) / det(I + kΣ)."""
    k = np.asarray(k, dtype=np.float64)
    s = np.where(rr > 1e-30, along / np.maximum(rr, 1e-30), 0.0)
    m = 1.0 + k * trace + k * k * np.maximum(det, 0.0)
    q = (1.0 + k * np.maximum(trace - s, 0.0)) / m
    return np.asarray(np.maximum(c, 0.0) ** (k * q) / np.sqrt(m))


def specular_of_normal(n: np.ndarray, a: np.ndarray, b: np.ndarray, h: np.ndarray,
                       k: float) -> np.ndarray:
    """The lobe's band-limited value for unit normals n (…, 3) with σ-scaled derivatives a, b
    and a unit h: what the emitted GLSL computes, in float64."""
    def dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return np.asarray(np.sum(u * v, axis=-1))
    r = h - n * dot(n, h)[..., None]
    trace = dot(a, a) + dot(b, b)
    along = dot(a, r) ** 2 + dot(b, r) ** 2
    det = dot(a, a) * dot(b, b) - dot(a, b) ** 2
    return specular_reference(dot(n, h), k, trace, along, dot(r, r), det)


def phong_of_normal(n: np.ndarray, a: np.ndarray, b: np.ndarray, i: np.ndarray, v: np.ndarray,
                    k: float) -> np.ndarray:
    """Phong's lobe max(reflect(i, n)·v, 0)^k band-limited, in float64 (unit i and v)."""
    ni = np.sum(n * i, axis=-1, keepdims=True)
    reflected = i - 2.0 * ni * n

    def d(t: np.ndarray) -> np.ndarray:
        return -2.0 * (np.sum(t * i, axis=-1, keepdims=True) * n + ni * t)
    return specular_of_normal(reflected, d(a), d(b), v, k)


def lambert_of_normal(n: np.ndarray, a: np.ndarray, b: np.ndarray,
                      light: np.ndarray) -> np.ndarray:
    """The Lambert ramp's band-limited value (module docstring), in float64."""
    from bandlimit.rewrite.closed_forms import max_  # the max rule's own reference

    def dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return np.asarray(np.sum(u * v, axis=-1))
    c = dot(n, light) * np.maximum(1.0 - 0.5 * (dot(a, a) + dot(b, b)), 0.0)
    w = np.minimum(np.sqrt(dot(a, light) ** 2 + dot(b, light) ** 2),
                   _HALF_SQRT2 * np.linalg.norm(light, axis=-1))
    return np.asarray(max_(c, 0.0, w))


LIGHT_FORMS: Mapping[LightKind, str] = {
    "specular": "E[max(N'·h, 0)^k] ≈ det(I + kΣ)^{-1/2}·max(n·h, 0)^{k·q}, "
                "q = (1 + k(tr Σ − r̂ᵀΣr̂)) / det(I + kΣ); Phong's dot(reflect(i, n), v): "
                "the same over R = reflect(i, n), Σ_R from dR = −2((dn·i)n + (n·i)dn)",
    "lambert": "E[max(N'·l, 0)] ≈ maxˆ((n·l)(1 − tr Σ/2), 0, min(σ√((a·l)² + (b·l)²), |l|/√2))",
}
