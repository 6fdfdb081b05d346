"""Fused helper calls: work that two band-limited helpers would repeat, done by one call.

After the rewrite, two patterns of helper calls share most of their work:

- **Value and slope.** A covariance term takes the x-derivative `bl_F_dx(args)` of a helper
  whose value `bl_F(args)` is computed too (checker, brick: the pulse trains and floors of
  each axis). Where both are used on one float, they become the two components of one
  `bl_F_vd(args)` call: one branch, the z-scores, exps, sin and cos of the regime computed
  once.
- **Periodic pulses.** `step(a, f) − step(b, f)` of one `f = fract(x)` is a difference of two
  pulse trains, `(a − F(u) + F(u − a)) − (b − F(u) + F(u − b))`: `F(u)` cancels. A linear
  combination (sums, differences, negations and constant scales) in which two pulse trains of
  one `(x, w)` appear with opposite coefficients becomes one `bl_pulsetrain_pair(x, a, b, w)`:
  two band-limited fracts instead of four.

- **No footprint.** `bl_step(edge, x, 0.0)` (a site whose argument has no slope, e.g. a
  comparison of hash values) is `step(edge, x)`, up to the value 1/2 exactly at the edge.

All are identities: the output's values are unchanged up to float rounding. The pass
returns the map from every old node to its replacement, so notes and names follow the nodes.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, field

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.node import rebuilt_map, topological
from bandlimit.ir.ops import Op

# value helper → its fused (value, slope) helper; the slope helper is the value's `_dx` twin
VALUE_SLOPE = {
    "bl_fract": "bl_fract_vd",
    "bl_floor": "bl_floor_vd",
    "bl_pulsetrain": "bl_pulsetrain_vd",
    "bl_step": "bl_step_vd",
}
PULSE = "bl_pulsetrain"
PAIR = "bl_pulsetrain_pair"

Rewrite = Callable[[Node, tuple[Node, ...]], Node | None]


@dataclass(frozen=True)
class Fused:
    """The fused DAG and where each old node went."""

    root: Node
    moved: dict[Node, Node]
    absorbed: dict[Node, tuple[Node, ...]] = field(default_factory=dict)  # new → old it merged


    def notes(self, old: Mapping[Node, str], live: Collection[Node]) -> dict[Node, str]:
        """The notes of `old` nodes on their live replacements; a merged node carries the notes
        of the nodes it absorbed, in order."""
        out = {self.moved.get(n, n): note for n, note in old.items()
               if self.moved.get(n, n) in live}
        for new, olds in self.absorbed.items():
            merged = [old[n] for n in dict.fromkeys(olds) if n in old]
            if new in live and merged and new not in out:
                out[new] = "\n".join(merged)
        return out


def _rebuild(root: Node, fn: Rewrite) -> Fused:
    """Bottom-up rewrite (as `ir.node.rebuild`), keeping the map from old nodes to new."""
    memo = rebuilt_map(root, fn)
    return Fused(memo[root], memo)


def _is_float(n: Node) -> bool:
    return n.type == ir.FLOAT


def _value_slope(root: Node) -> Fused:
    """`bl_F(args)` and `bl_F_dx(args)` both used, on floats → swizzles of `bl_F_vd(args)`."""
    calls = {(n.attr, n.args) for n in topological(root) if n.op == Op.HELPER and _is_float(n)}
    fusable = {(name, args) for name, args in calls
               if name in VALUE_SLOPE and (f"{name}_dx", args) in calls}

    def fuse(old: Node, new_args: tuple[Node, ...]) -> Node | None:
        if old.op != Op.HELPER or not _is_float(old):
            return None
        name = str(old.attr)
        value = name[:-3] if name.endswith("_dx") else name
        if (value, old.args) not in fusable:
            return None
        pair = ir.helper(VALUE_SLOPE[value], ir.VEC2, new_args)
        return ir.swizzle(pair, (1,) if name.endswith("_dx") else (0,))

    return _rebuild(root, fuse)


def _linear_terms(n: Node, scale: float, terms: dict[Node, float], seen: list[Node],
                  depth: int = 0) -> float:
    """Accumulate `scale · n` as Σ coef·term into `terms` (the nodes passed through into
    `seen`); returns the constant part."""
    seen.append(n)
    if depth < 8 and _is_float(n):
        if n.op == Op.CONST:
            return scale * float(n.attr[0])
        if n.op in (Op.ADD, Op.SUB):
            a, b = n.args
            sign = 1.0 if n.op == Op.ADD else -1.0
            return (_linear_terms(a, scale, terms, seen, depth + 1)
                    + _linear_terms(b, sign * scale, terms, seen, depth + 1))
        if n.op == Op.NEG:
            return _linear_terms(n.args[0], -scale, terms, seen, depth + 1)
        if n.op == Op.MUL and any(a.op == Op.CONST and _is_float(a) for a in n.args):
            c, x = n.args if n.args[0].op == Op.CONST else n.args[::-1]
            return _linear_terms(x, scale * float(c.attr[0]), terms, seen, depth + 1)
    terms[n] = terms.get(n, 0.0) + scale
    return 0.0


def _pulse_key(n: Node) -> tuple[Node, Node] | None:
    """(x, w) of a float `bl_pulsetrain(x, c, w)` call."""
    if n.op == Op.HELPER and n.attr == PULSE and _is_float(n):
        return n.args[0], n.args[2]
    return None


def _paired(terms: dict[Node, float]) -> list[tuple[float, Node]] | None:
    """The terms with the first two pulse trains of one (x, w) and opposite coefficients
    merged into one pair call; None where there are none."""
    seen: dict[tuple[Node, Node], Node] = {}
    for term, coef in terms.items():
        key = _pulse_key(term)
        if key is None or coef == 0.0:
            continue
        other = seen.get(key)
        if other is not None and terms[other] == -coef:
            x, w = key
            pair = ir.helper(PAIR, ir.FLOAT, [x, other.args[1], term.args[1], w])
            rest = [(c, t) for t, c in terms.items() if t not in (term, other)]
            return [(terms[other], pair), *rest]
        seen.setdefault(key, term)
    return None


def _sum(constant: float, terms: list[tuple[float, Node]]) -> Node:
    out: Node | None = None
    for coef, term in terms:
        if coef == 0.0:
            continue
        scaled = term if coef == 1.0 else ir.neg(term) if coef == -1.0 else \
            ir.mul(ir.fconst(coef), term)
        out = scaled if out is None else ir.add(out, scaled)
    if out is None:
        return ir.fconst(constant)
    return out if constant == 0.0 else ir.add(out, ir.fconst(constant))


def _pulse_pairs(root: Node) -> Fused:
    """Linear combinations holding two pulse trains of one (x, w), opposite signs → one pair."""

    absorbed: dict[Node, tuple[Node, ...]] = {}
    inverse: dict[Node, Node] = {}  # new node → old, for the nodes the flattening passes

    def pair(old: Node, new_args: tuple[Node, ...]) -> Node | None:
        node = old if new_args == old.args else Node(old.op, old.type, new_args, old.attr)
        inverse.setdefault(node, old)
        if old.op not in (Op.ADD, Op.SUB) or not _is_float(old):
            return None
        terms: dict[Node, float] = {}
        seen: list[Node] = []
        constant = _linear_terms(node, 1.0, terms, seen)
        merged = _paired(terms)
        if merged is None:
            return None
        out = _sum(constant, merged)
        absorbed[out] = tuple(inverse.get(n, n) for n in seen)
        return out

    done = _rebuild(root, pair)
    return Fused(done.root, done.moved, absorbed)


def _zero_width(root: Node) -> Fused:
    """`bl_step(edge, x, 0)` → `step(edge, x)`."""

    def plain(old: Node, new_args: tuple[Node, ...]) -> Node | None:
        if old.op != Op.HELPER or old.attr != "bl_step":
            return None
        w = new_args[-1]
        if w.op != Op.CONST or any(v != 0.0 for v in w.attr):
            return None
        edge, x = new_args[:2]
        return ir.call("step", [edge, x])

    return _rebuild(root, plain)


def fuse_helpers(root: Node) -> Fused:
    """Zero-width steps, pulse pairs (they consume pulse-train values), then value–slope
    fusion."""
    steps = _zero_width(root)
    pairs = _pulse_pairs(steps.root)
    slopes = _value_slope(pairs.root)
    moved = {old: slopes.moved.get(pairs.moved.get(mid, mid), pairs.moved.get(mid, mid))
             for old, mid in steps.moved.items()}
    before = {new: old for old, new in steps.moved.items()}
    absorbed = {slopes.moved.get(new, new): tuple(before.get(n, n) for n in olds)
                for new, olds in pairs.absorbed.items()}
    return Fused(slopes.root, moved, absorbed)
