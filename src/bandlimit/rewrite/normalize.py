"""Normalisation: the spellings of the composite patterns rewritten to their canonical forms
before the sites are found, so that patterns are matched on meaning (DESIGN §8).

`patterns.py` knows one spelling per pattern. This pass, bottom-up over the DAG, rewrites the
others to it (each equal to the original for every value, or everywhere but on a set of measure
zero, the edges of a step, where the original's value is itself a matter of rounding):

| spelling                                         | canonical form                         |
|--------------------------------------------------|----------------------------------------|
| `step(e, k·fract(u) + m)`, `step(e, mod(x, c))`  | `step((e − m)/k, fract(u))` (or lower) |
| `step(0.9, fract(p))` (a scalar edge, vector x)  | `step(vec2(0.9), fract(p))`            |
| `step(a, f) − step(b, f)`, `step(a, f)·step(f, b)` | `step(fract(u − a), b − a)` (one train) |
| `fract(u) > c ? A : B` (A, B uniform), `float(·)` | `mix(B, A, step(c, fract(u)))`         |
| `&&`, `||`, `!=`, `!` of such comparisons        | products and sums of the pulses        |
| `abs(k·fract(u) − k/2)`, `abs(mod(x, 2.0) − 1)`  | `|k|·abs(fract(u) − 0.5)`              |
| `min(fract(u), 1.0 − fract(u))`                  | `0.5 − abs(fract(u) − 0.5)`            |
| `mod(c.x ± c.y [± c.z], 2.0)`, `c = floor(v)`    | `mod(floor(v.x) + floor(v.y) …, 2.0)`  |
| `max(P, Q)`, `min(P, Q)`, `abs(P − Q)` of pulses | `P + Q − PQ`, `PQ`, `P + Q − 2PQ`      |
| `K > 0.5`, `K == 1.0`, `step(0.5, K)`, K 0/1     | `K` (checkers and pulses, strictness kept) |
| `fract(fract(u) + m)`, m an integer            | `fract(u)`                             |
| `smoothstep(a, b, k·fract(u) + m)`, b − a ≤ 10⁻³·|k| | `step((a + b)/2, …)` (not exact: below) |
| `step(v, f(y))`, f monotone or a sinusoid       | `step(f⁻¹(v), y)`, pulses (`level_sets.py`) |
| `x·sign(x)`, `sign(x)·x`                         | `abs(x)`                               |
| `abs(fract(u))`, `abs(mod(x, c))`, constant c > 0 | `fract(u)`, `mod(x, c)` (never negative) |
| `sign(k·fract(u) + m)`                           | `2·step(…) − 1` of its pulse train     |
| `S(a, b, f)·(1 − S(c, d, f))`, S smoothstep, b ≤ c | `S(a, b, f) − S(c, d, f)` (a plateau) |

The narrow smoothstep is the one rewrite that is not an identity: it differs inside its ramp,
at most 10⁻³ of each period (`_narrow_smoothstep`; docs/builtins.md, "Boxes in a tile").

(`mod(x, c) = c·fract(x/c)`, `x − floor(x) = fract(x)`, one component of a vector `fract`,
`floor`, `mod` or `step` is that call on the component; constant scales and offsets fold.)
User functions are inlined and `const` parameters folded by the front end, so the same
spellings inside helpers are seen here too. A node no rule knows is kept as it is: the pass
changes nothing else, and the canonical forms are fixed points (the pass is idempotent).

Only the default configurations normalise (`normalize_program`): the `dorn2015` baseline has no
composite patterns, and `adhoc` must smooth the steps the user wrote, not ours.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from functools import lru_cache
from typing import TypeVar

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.node import topological, unvisited
from bandlimit.ir.ops import Op
from bandlimit.ir.program import InlinedCall, Program
from bandlimit.rewrite.identities import IDENTITIES, parity_terms, vector_box, xor
from bandlimit.rewrite.level_sets import level_set
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.spelling import (
    Pulse,
    affine,
    analytic,
    fconst_like,
    floored,
    is_call,
    is_uniform,
    linear_saw,
    pulse,
    scalar_const,
    shifted,
    step_of,
)

Rule = Callable[[Node], "Node | None"]
V = TypeVar("V")


def _typed_edge(t: Node, like: Node) -> Node:
    """An edge of the type of the fract it is compared with (a scalar edge splat)."""
    if t.type == like.type:
        return t
    value = scalar_const(t)
    return fconst_like(value, like) if value is not None else ir.construct(like.type, [t])


def _solve(e: Node, k: float, m: float) -> Node:
    """`(e − m)/k`, folded where `e` is a constant."""
    value = scalar_const(e)
    if value is not None:
        return ir.const((value - m) / k, e.type)
    out = e if m == 0.0 else ir.sub(e, ir.fconst(m))
    return out if k == 1.0 else ir.div(out, ir.fconst(k))


def threshold(x: Node, e: Node, above: bool) -> Node | None:
    """The indicator of `x ≥ e` (`above`) or `x ≤ e` as a canonical pulse train, where `x` is
    a scaled and offset sawtooth and `e` uniform; else None."""
    saw = linear_saw(x)
    if saw is None:
        return level_set(x, e, above, _threshold_or_step)
    if saw.scale == 0.0 or not is_uniform(e):
        return None
    if e.type != x.type and not e.type.is_scalar:
        return None
    edge = _typed_edge(_solve(e, saw.scale, saw.offset), saw.fract)
    upper = above == (saw.scale > 0.0)
    return step_of(Pulse(saw.fract, edge, upper))


def _threshold_or_step(y: Node, e: Node, above: bool) -> Node:
    """What a level set leaves on its innermost argument: a pulse train of a sawtooth, else the
    plain step (`level_sets.py`)."""
    out = threshold(y, e, above)
    if out is not None:
        return out
    return ir.call("step", [e, y] if above else [y, e])


def _is_checker(n: Node) -> bool:
    return (is_call(n, "mod") and n.type == ir.FLOAT and scalar_const(n.args[1]) == 2.0
            and n.args[0].op == Op.ADD and all(is_call(a, "floor")
                                               for a in parity_terms(n.args[0])))


def two_valued(x: Node, e: Node, above: bool, strict: bool) -> Node | None:
    """`x ≥ e` (`above`; `x > e` if `strict`) or `x ≤ e` (`<`) where `x = k·b + m` of a 0/1
    value `b` (a checker, a pulse) and `e` a constant: `b`, `1 − b`, or the constant it is
    (`mod(floor(a) + floor(b), 2.0) > 0.5` is the checker itself). Strictness matters here,
    unlike for a sawtooth: `b > 0.0` is `b`, `b >= 0.0` is 1."""
    base, k, m = affine(x)
    value = scalar_const(e)
    if value is None or not (_is_checker(base) or _scalar_pulse(base) is base):
        return None
    holds = []
    for b in (k * 0.0 + m, k * 1.0 + m):
        if above:
            holds.append(b > value if strict else b >= value)
        else:
            holds.append(b < value if strict else b <= value)
    if holds[0] == holds[1]:
        return ir.fconst(1.0 if holds[0] else 0.0)
    return base if holds[1] else complement(base)


def complement(s: Node) -> Node:
    """`1 − s` of an indicator (of a pulse too: its band-limited form is linear in it)."""
    return ir.sub(ir.const(1.0, s.type), s)


# -- step(e, x) and step(x, e) ------------------------------------------------------------------
def _step(n: Node) -> Node | None:
    if not is_call(n, "step"):
        return None
    a, b = n.args
    out = two_valued(b, a, True, False) or two_valued(a, b, False, False)
    out = out or threshold(b, a, above=True)
    if out is None:
        out = threshold(a, b, above=False)
    return out if out is not None and out.type == n.type else None


# -- step(a, f) − step(b, f) ------------------------------------------------------------------
def _box(f: Node, a: float, b: float) -> Node | None:
    """The indicator of `a ≤ fract(u) < b` as one pulse train (`fract(u − a) ≤ b − a`)."""
    a, b = max(a, 0.0), min(b, 1.0)
    if a >= b or (a == 0.0 and b == 1.0):
        return None
    if a == 0.0:
        return step_of(Pulse(f, fconst_like(b, f), False))
    if b == 1.0:
        return step_of(Pulse(f, fconst_like(a, f), True))
    shifted_fract = ir.call("fract", [shifted(f.args[0], -a)])
    return step_of(Pulse(shifted_fract, fconst_like(b - a, f), False))


def _difference(n: Node) -> Node | None:
    if n.op != Op.SUB:
        return None
    p, q = pulse(n.args[0]), pulse(n.args[1])
    if p is None or q is None or p.fract is not q.fract or p.upper != q.upper:
        return None
    a, b = scalar_const(p.edge), scalar_const(q.edge)
    if a is None or b is None:
        return None
    out = _box(p.fract, a, b) if p.upper else _box(p.fract, b, a)
    return out if out is not None and out.type == n.type else None


# -- comparisons: selects and float(bool) ---------------------------------------------------------
def _compare(c: Node) -> Node | None:
    lo, hi = c.args if c.op in (Op.LT, Op.LE) else (c.args[1], c.args[0])  # lo < hi
    if lo.type.scalar != "float":
        return None
    strict = c.op in (Op.LT, Op.GT)
    out = two_valued(lo, hi, False, strict) or two_valued(hi, lo, True, strict)
    out = out or threshold(lo, hi, above=False)
    return out if out is not None else threshold(hi, lo, above=True)


def _equal(c: Node) -> Node | None:
    """`b == v` or `b != v` of a 0/1 value `b` (`mod(c.x + c.y, 2.0) == 1.0`)."""
    if c.op not in (Op.EQ, Op.NE) or c.args[0].type != ir.FLOAT:
        return None
    for x, e in (c.args, reversed(c.args)):
        below, above = two_valued(x, e, False, False), two_valued(x, e, True, False)
        if below is not None and above is not None:  # x ≤ v and x ≥ v
            eq = ir.mul(below, above)  # of one b: b·b = b, b·(1 − b) = 0 (folded below)
            eq = above if below.op == Op.CONST and below.attr == (1.0,) else eq
            eq = below if above.op == Op.CONST and above.attr == (1.0,) else eq
            return eq if c.op == Op.EQ else complement(eq)
    return None


def _is_logic(c: Node) -> bool:
    return c.op == Op.NOT or (c.op in (Op.AND, Op.OR, Op.XOR, Op.NE, Op.EQ)
                              and c.args[0].type == ir.BOOL)


def indicator(c: Node) -> Node | None:
    """A bool condition of pulse comparisons (with `&& || ^^ != == !`) as a float that is 1
    where it holds, else None. Post-order with an explicit stack, leftmost operand first, so
    that a chain of thousands of `&&` neither recurses nor is walked past its first operand
    that is no pulse comparison."""
    done: list[Node] = []
    stack: list[tuple[Node, bool]] = [(c, False)]
    while stack:
        node, expanded = stack.pop()
        if _is_logic(node) and not expanded:
            stack.append((node, True))
            stack.extend((a, False) for a in reversed(node.args))
        elif node.op == Op.NOT:
            done.append(complement(done.pop()))
        elif _is_logic(node):
            q, p = done.pop(), done.pop()
            done.append(_combine(node.op, p, q))
        else:
            s = _compare(node) if node.op in (Op.LT, Op.LE, Op.GT, Op.GE) else _equal(node)
            if s is None:
                return None
            done.append(s)
    (out,) = done
    return out


def _meet(p_node: Node, q_node: Node) -> Node | None:
    """`[f ≥ a]·[f ≤ b]` of two pulses of one `f` as one pulse train (the box), else None."""
    p, q = pulse(p_node), pulse(q_node)
    if p is None or q is None or p.fract is not q.fract or p.upper == q.upper:
        return None
    lo, hi = (p, q) if p.upper else (q, p)
    a, b = scalar_const(lo.edge), scalar_const(hi.edge)
    if a is None or b is None:
        return vector_box(p.fract, lo.edge, hi.edge)
    return _box(p.fract, a, b)


def _product(n: Node) -> Node | None:
    if n.op != Op.MUL or n.args[0].type != n.args[1].type:
        return None
    out = _meet(*n.args)
    return out if out is not None and out.type == n.type else None


def _combine(op: str, p: Node, q: Node) -> Node:
    pq = ir.mul(p, q)
    if op == Op.AND:
        box = _meet(p, q)
        return box if box is not None else pq
    if op == Op.OR:
        return ir.sub(ir.add(p, q), pq)
    return complement(xor(p, q)) if op == Op.EQ else xor(p, q)


# what may be infinite or NaN where a select does not take it (`mix` would multiply it by 0)
_PARTIAL = frozenset({"log", "log2", "pow", "sqrt", "inversesqrt", "tan", "asin", "acos", "exp",
                      "exp2", "acosh", "atanh", "normalize"})


@lru_cache(maxsize=4096)
def _total(n: Node) -> bool:
    """Whether `n` is finite wherever its inputs are (no division by a varying value, no
    built-in with a restricted domain or an overflow)."""
    return not any((m.op == Op.DIV and not is_uniform(m.args[1]))
                   or (m.op == Op.CALL and m.attr in _PARTIAL) for m in topological(n))


def _select(n: Node) -> Node | None:
    if n.op != Op.SELECT or n.type.scalar != "float" or n.type.is_matrix or n.type.is_array:
        return None
    cond, a, b = n.args
    # Uniform branches only: a chain of selects whose branches vary (`if (q >= k) col = …`,
    # nested `?:`) has nested conditions, and a chain of blends multiplies their means as if
    # they were independent; the select rule's blend, tuned, does better on those (Suite B
    # fire).
    if not (is_uniform(a) and is_uniform(b) and _total(a) and _total(b)):
        return None
    s = indicator(cond)
    if s is None:
        return None
    va, vb = scalar_const(a), scalar_const(b)
    if n.type.is_scalar and (va, vb) == (1.0, 0.0):
        return s
    if n.type.is_scalar and (va, vb) == (0.0, 1.0):
        return complement(s)
    return ir.call("mix", [b, a, s])


def _to_float(n: Node) -> Node | None:
    if n.op != Op.CONSTRUCT or n.type != ir.FLOAT or len(n.args) != 1:
        return None
    return indicator(n.args[0]) if n.args[0].type == ir.BOOL else None


# -- triangle waves -------------------------------------------------------------------------------
def _triangle_of(f: Node, scale: float) -> Node:
    tri = ir.call("abs", [ir.sub(f, ir.fconst(0.5))])
    return tri if scale == 1.0 else ir.mul(tri, ir.fconst(scale))


def _triangle(n: Node) -> Node | None:
    if not is_call(n, "abs") or n.type.scalar != "float":
        return None
    (x,) = n.args
    xor = _pulse_xor(x)
    if xor is not None:
        return xor
    saw = linear_saw(x)
    if saw is None or saw.scale == 0.0 or saw.offset != -0.5 * saw.scale:
        return None
    out = _triangle_of(saw.fract, abs(saw.scale))
    return out if out.type == n.type and out is not n else None


def _fold_min(n: Node) -> Node | None:
    """`min(f, 1 − f)` = `0.5 − abs(f − 0.5)` for `f = fract(u)`."""
    if not is_call(n, "min") or len(n.args) != 2:
        return None
    p, q = linear_saw(n.args[0]), linear_saw(n.args[1])
    if p is None or q is None or p.fract is not q.fract or p.fract.type != n.type:
        return None
    if {(p.scale, p.offset), (q.scale, q.offset)} != {(1.0, 0.0), (-1.0, 1.0)}:
        return None
    return ir.sub(ir.fconst(0.5), _triangle_of(p.fract, 1.0))


# -- checkers and unions of pulses ----------------------------------------------------------------
def _checker(n: Node) -> Node | None:
    if not is_call(n, "mod") or n.type != ir.FLOAT or scalar_const(n.args[1]) != 2.0:
        return None
    x = n.args[0]
    if x.op not in (Op.ADD, Op.SUB):
        return None
    terms = [floored(t) for t in parity_terms(x)]
    if len(terms) > 3 or any(t is None or t.type != ir.FLOAT for t in terms):
        return None
    total = ir.call("floor", [terms[0]])  # type: ignore[list-item]
    for t in terms[1:]:
        total = ir.add(total, ir.call("floor", [t]))  # type: ignore[list-item]
    out = ir.call("mod", [total, n.args[1]])
    return out if out is not n else None


def _scalar_pulse(n: Node) -> Node | None:
    p = pulse(n)
    return step_of(p) if p is not None and p.fract.type == ir.FLOAT == n.type else None


def _pulse_xor(x: Node) -> Node | None:
    """`abs(P − Q)` of two scalar pulses: their exclusive or."""
    if x.op != Op.SUB:
        return None
    p, q = _scalar_pulse(x.args[0]), _scalar_pulse(x.args[1])
    return _combine(Op.XOR, p, q) if p is not None and q is not None else None


def _union(n: Node) -> Node | None:
    """`max` (union) and `min` (intersection) of two scalar pulses."""
    if not (is_call(n, "max") or is_call(n, "min")) or len(n.args) != 2 or n.type != ir.FLOAT:
        return None
    p, q = _scalar_pulse(n.args[0]), _scalar_pulse(n.args[1])
    if p is None or q is None:
        return None
    return _combine(Op.OR if n.attr == "max" else Op.AND, p, q)


NARROW_RAMP = 1e-3  # a smoothstep ramp this narrow against its sawtooth's period is a step


def _narrow_smoothstep(n: Node) -> Node | None:
    """`smoothstep(a, b, k·fract(u) + m)`, constant edges, whose ramp `b − a` is at most
    NARROW_RAMP·|k| (the Book of Shaders' boxes: `smoothstep(s, s + 0.001, fract(p))`): the
    threshold at the ramp's middle, a pulse train. Not an identity: they differ inside the ramp
    only, by at most ½ on that fraction of each period; left a smoothstep of a sawtooth, the
    rules compose it over the smoothed `fract` (a box where the footprint spans many tiles,
    not its area)."""
    if not is_call(n, "smoothstep") or n.type.scalar != "float":
        return None
    a, b, x = n.args
    saw = linear_saw(x)
    if (saw is None or a.op != Op.CONST or b.op != Op.CONST or a.type != b.type
            or not (a.type == x.type or a.type.is_scalar)):
        return None
    ramps = [float(hi) - float(lo) for lo, hi in zip(a.attr, b.attr)]
    if not all(0.0 < r <= NARROW_RAMP * abs(saw.scale) for r in ramps):
        return None
    middle = ir.const(tuple(0.5 * (float(lo) + float(hi)) for lo, hi in zip(a.attr, b.attr)),
                      a.type)
    return threshold(x, middle, above=True)


def _sign_of_sawtooth(n: Node) -> Node | None:
    """`sign` of a sawtooth is `2·[x ≥ 0] − 1` (but on the edge, where it is 0): a pulse train
    (Suite B bricks' `row = 0.5 − 0.5·sign(5.0 − mod(X.y, 10.0))`, compared with 1)."""
    if not is_call(n, "sign") or n.type != ir.FLOAT:
        return None
    above = threshold(n.args[0], ir.fconst(0.0), above=True)
    found = pulse(above) if above is not None else None
    if above is None or found is None or not analytic(found.fract.args[0]):
        return None  # a sawtooth with a plateau can sit on 0, where sign is 0 (fuzz 5093)
    edge = scalar_const(found.edge)
    if edge is not None and (edge <= 0.0 or edge >= 1.0):  # never negative (`sign(mod(x, c))`)
        return ir.fconst(1.0 if (edge <= 0.0) == found.upper else -1.0)
    return ir.sub(ir.mul(ir.fconst(2.0), above), ir.fconst(1.0))


RULES: tuple[Rule, ...] = (_step, _difference, _product, _select, _to_float, _triangle,
                           _fold_min, _checker, _union, *IDENTITIES, _narrow_smoothstep,
                           _sign_of_sawtooth)


# -- the pass -------------------------------------------------------------------------------------
def _canonical(n: Node) -> Node:
    """`n` rewritten by the rules until none applies (each rewrite is a canonical form, so this
    takes one or two rounds)."""
    for _ in range(8):
        for rule in RULES:
            out = rule(n)
            if out is not None and out is not n:
                n = out
                break
        else:
            return n
    return n


def normalize(root: Node) -> tuple[Node, dict[Node, Node]]:
    """The normalised DAG and, for every original node, its normalised node."""
    memo: dict[Node, Node] = {}
    for node in topological(root):
        args = tuple(memo[a] for a in node.args)
        plain = node if args == node.args else Node(node.op, node.type, args, node.attr)
        memo[node] = _canonical(plain) if node.op in _ROOTS else plain
    return memo[root], memo


# the ops at which some rule may apply (the rest are only rebuilt)
_ROOTS = frozenset({Op.CALL, Op.SUB, Op.MUL, Op.SELECT, Op.CONSTRUCT})


def _carried(table: Mapping[Node, V], memo: Mapping[Node, Node]) -> dict[Node, V]:
    """A side table keyed by the normalised nodes (the first original of a node wins)."""
    out: dict[Node, V] = {}
    for old, value in table.items():
        out.setdefault(memo.get(old, old), value)
    return out


def normalize_program(program: Program, options: RewriteOptions) -> Program:
    """The program with its pattern spellings normalised (the default configurations only);
    spans, names and inlined calls follow their nodes, and the nodes a rule built take the span
    of the node they replace (site reports keep their lines)."""
    if not options.patterns or options.adhoc or options.table1_only:
        return program
    result, memo = normalize(program.result)
    if result is program.result:
        return program
    spans = _carried(program.spans, memo)
    known: set[Node] = set(memo)  # the nodes a rule built are the others
    for old, span in program.spans.items():
        new = memo.get(old)
        if new is not None and new is not old:
            built = unvisited(new, known)
            for m in built:
                spans.setdefault(m, span)
            known.update(built)
    calls = {memo.get(k, k): InlinedCall(c.name, tuple(memo.get(a, a) if a is not None else None
                                                        for a in c.args))
             for k, c in program.calls.items()}
    return replace(program, result=result, spans=spans, names=_carried(program.names, memo),
                   calls=calls)
