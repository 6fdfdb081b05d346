"""Which sub-expressions come out *exactly* band-limited (a side table keyed by node).

After the rewrite, a node's value is the exact Gaussian convolution of the original node when:
- it does not vary over the image (constants, uniforms), or is affine in the spatial input
  (the Gaussian mean of an affine function is its value);
- it is a replaced site whose rule is an exact convolution and whose smoothed argument is affine
  (then its footprint is exact too); composite patterns count as their own rule;
- it is a linear combination of exact terms (convolution is linear: ±, scaling by constants);
- it is a product of exact factors over disjoint input dimensions (the paper's §3.1: the kernel
  factors when it is axis-aligned; under a rotated footprint the covariance term corrects it
  to first order, so such products are exact for axis-aligned views).
Everything else is an approximation, for the search to judge.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from bandlimit.analysis.candidates import Site
from bandlimit.analysis.dependence import input_dependence
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op

LINEAR_OPS = frozenset({"add", "sub", "neg", "swizzle", "construct", "index"})


def affine_nodes(root: Node, point: Node,
                 dependence: Mapping[Node, frozenset[int]] | None = None) -> set[Node]:
    """Nodes that are affine functions of `point` (everything that does not vary included)."""
    deps = dependence if dependence is not None else input_dependence(root, point)
    affine: set[Node] = set()
    for n in topological(root):
        if not deps[n] or n is point:
            affine.add(n)
        elif n.op in LINEAR_OPS and all(a in affine for a in n.args):
            affine.add(n)
        elif n.op in (Op.MUL, Op.DIV) and all(a in affine for a in n.args):
            # affine × (something constant over the image) stays affine; affine × affine does not
            if not deps[n.args[1]] or (n.op == Op.MUL and not deps[n.args[0]]):
                affine.add(n)
    return affine


def exact_nodes(root: Node, point: Node, chosen: Mapping[Node, Site],
                exact_rule: Callable[[Site], bool],
                smoothed: Callable[[Site], Node],
                dependence: Mapping[Node, frozenset[int]] | None = None) -> dict[Node, bool]:
    """For every node: is its rewritten value exactly band-limited? `chosen` maps the replaced
    sites' nodes to their sites, `exact_rule(site)` says whether its rule (or the pattern it
    matched) is an exact convolution, `smoothed(site)` is its smoothed argument; `dependence` is
    the caller's `input_dependence(root, point)`, if it has one."""
    deps = dependence if dependence is not None else input_dependence(root, point)
    affine = affine_nodes(root, point, deps)
    exact: dict[Node, bool] = {}
    for n in topological(root):
        site = chosen.get(n)
        if n in affine or not deps[n]:
            exact[n] = True
        elif site is not None and site.kind == "call":
            exact[n] = exact_rule(site) and smoothed(site) in affine
        elif site is not None and site.kind == "product" and exact_rule(site):
            exact[n] = smoothed(site) in affine  # a moment form of one fract (rewrite/moments.py)
        elif site is not None and site.kind == "product":
            a, b = n.args
            exact[n] = exact[a] and exact[b] and (a in affine and a is b or not deps[a] & deps[b])
        elif n.op in LINEAR_OPS:
            exact[n] = all(exact[a] for a in n.args)
        elif n.op in (Op.MUL, Op.DIV):
            a, b = n.args
            scaling = not deps[b] or (n.op == Op.MUL and not deps[a])
            exact[n] = exact[a] and exact[b] and (scaling
                                                  or (n.op == Op.MUL and not deps[a] & deps[b]))
        else:
            exact[n] = False
    return exact
