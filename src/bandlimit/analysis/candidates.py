"""Candidate sites: the nodes the compiler may replace with a band-limited form.

Three kinds (DESIGN §3, the paper's §4.1):
- `call`: a call of a built-in that has a rule in the rule table, whose band-limited argument
  varies over the image (a site on a constant has nothing to smooth);
- `product`: `a * b` of two varying float factors, including squares `a * a` (the paper's
  `x²` row); replacing it adds the covariance of the factors under the pixel kernel;
- `select`: the φ-merge of an `if`/`?:` whose condition compares varying floats; replacing
  it blends the branches by the band-limited step of the comparison.

Sites are numbered in a deterministic (topological) order; that index is the genome bit.

A call site carries what matched it (`Site.matched`): the rewrite's rule-table record with the
argument it smooths, typed here only by the `SiteRule` protocol, so this layer never imports
the rewrite (DESIGN §2) and the rewrite never matches a site again.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass
from typing import Literal, Protocol

from bandlimit.analysis.dependence import input_dependence
from bandlimit.ir import Node
from bandlimit.ir.node import demanded, topological
from bandlimit.ir.ops import Op

# the rewrite adds "texture", "gabor", "noise", "cell", "sampled" and "lighting" sites
# (rewrite/sites.py)
SiteKind = Literal["call", "product", "select", "texture", "gabor", "noise", "cell", "sampled",
                   "lighting"]

# The built-ins of the paper's Table 1 (`bandlimit check` counts these and squares).
TABLE1_CALLS = frozenset({"fract", "abs", "floor", "ceil", "cos", "sin", "clamp", "step", "trunc"})

COMPARISONS = frozenset({Op.LT, Op.LE, Op.GT, Op.GE})


class SiteRule(Protocol):
    """What matched a call site (opaque to the analyses): at least the rule's name."""

    @property
    def name(self) -> str: ...


@dataclass(frozen=True, slots=True)
class BuiltinCall:
    """A call site matched by built-in name alone (`table1_call`, what `bandlimit check` counts)."""

    name: str


@dataclass(frozen=True)
class Site:
    index: int
    node: Node
    kind: SiteKind
    rule: str  # the rule-table name for calls; "square", "product" or "select" otherwise
    matched: SiteRule | None = None  # what matched a call site (the rewrite's `rules.Matched`)

    def describe(self, line: int | None = None) -> str:
        where = f" (line {line})" if line else ""
        return f"site {self.index}: {self.rule}{where}"


def condition_leaves(cond: Node) -> list[Node]:
    """The operands of a bool condition's && || ! tree, left to right (iteratively: glslang
    accepts chains of thousands of operands, deeper than Python's recursion limit)."""
    leaves, stack = [], [cond]
    while stack:
        n = stack.pop()
        if n.op in (Op.AND, Op.OR, Op.NOT):
            stack.extend(reversed(n.args))
        else:
            leaves.append(n)
    return leaves


def smooth_condition(cond: Node, varying: Mapping[Node, frozenset[int]]) -> bool:
    """True when a bool condition is built from comparisons of floats (with && || !) and varies."""
    return all(c.op in COMPARISONS and c.args[0].type.scalar == "float" and bool(varying[c])
               for c in condition_leaves(cond))


_HARD = COMPARISONS | {Op.EQ, Op.NE}


def past_hard_edges(root: Node, smooth_selects: Collection[Node]) -> frozenset[Node]:
    """The nodes that reach `root` along some path that crosses no hard comparison.

    A comparison whose result is used as is (a select that is not a site, `&&` with a uniform
    test, `float(a < b)`) draws the same hard edge whatever its operands are: smoothing
    below it only moves the edge by an amount that depends on the footprint, which aliases no
    less and can land the edge in the wrong place (fuzz seed 715: `abs`/square sites inside
    `pow(abs(min(1, p.y)), 2) < 1 && t < 3.96`). The conditions of `smooth_selects` (the
    select sites, blended by the band-limited step of their comparisons) are not hard.
    """
    def children(n: Node) -> tuple[Node, ...]:
        if n.op in _HARD:
            return ()
        if n.op != Op.SELECT:
            return n.args
        if n not in smooth_selects:
            return n.args[1:]
        return n.args[1:] + tuple(a for c in condition_leaves(n.args[0]) for a in c.args)

    return frozenset(demanded(root, (), children))


Varies = Callable[[Node], bool]
CallSite = Callable[[Node, Varies], "SiteRule | None"]


def table1_call(node: Node, varies: Varies) -> SiteRule | None:
    """A call of a Table 1 built-in on a varying argument (what `bandlimit check` counts)."""
    if node.op != Op.CALL or node.attr not in TABLE1_CALLS or node.type.scalar != "float":
        return None
    return BuiltinCall(node.attr) if any(varies(a) for a in node.args) else None


def candidate_sites(root: Node, point: Node | None = None, call_site: CallSite = table1_call,
                    kinds: Collection[SiteKind] = ("call", "product"),
                    varying: Mapping[Node, frozenset[int]] | None = None) -> list[Site]:
    """The candidate sites under `root`, in topological order.

    `call_site(node, varies)` matches a call node to what band-limits it, or None; `varies`
    tells whether a node depends on the spatial input `point` (default: the first input node),
    from `varying` when the caller has computed the dependence already.
    """
    nodes = topological(root)
    if point is None:
        inputs = [n for n in nodes if n.op == Op.INPUT]
        point = inputs[0] if inputs else None
    if varying is None:
        varying = (input_dependence(root, point) if point is not None
                   else {n: frozenset() for n in nodes})
    varies: Varies = lambda n: bool(varying[n])  # noqa: E731
    sites: list[Site] = []

    def add(node: Node, kind: SiteKind, rule: str, matched: SiteRule | None = None) -> None:
        sites.append(Site(len(sites), node, kind, rule, matched))

    for n in nodes:
        matched = call_site(n, varies) if n.op == Op.CALL and "call" in kinds else None
        if matched is not None:
            add(n, "call", matched.name, matched)
        elif (n.op == Op.MUL and "product" in kinds and n.type.scalar == "float"
              and not n.type.is_matrix and all(not a.type.is_matrix for a in n.args)
              and all(varying[a] for a in n.args)):
            add(n, "product", "square" if n.args[0] is n.args[1] else "product")
        elif (n.op == Op.SELECT and "select" in kinds and n.type.scalar == "float"
              and smooth_condition(n.args[0], varying)):
            add(n, "select", "select")
    return sites
