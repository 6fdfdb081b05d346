"""Which replaced sites are *exactly* band-limited (a side table keyed by site index).

A site's band-limited form is exact when its rule is an exact Gaussian convolution and its
smoothed argument is an affine function of the spatial input (then its footprint is exact too).
Linear combinations of exact terms stay exact; so do products of exact factors over disjoint
input dimensions (the paper's §3.1: the kernel factors when it is axis-aligned).
"""

from __future__ import annotations

from collections.abc import Sequence

from bandlimit.analysis.candidates import Site
from bandlimit.ir import Node
from bandlimit.ir.node import topological

APPROXIMATE_RULES = frozenset({"fract_box", "fract_tent", "product", "select"})
LINEAR_OPS = frozenset({"add", "sub", "neg", "swizzle", "construct"})


def affine_nodes(root: Node, point: Node) -> set[Node]:
    """Nodes that are affine functions of `point` (constants and uniforms included)."""
    affine: set[Node] = set()
    for n in topological(root):
        if n.op in ("const", "uniform") or n is point:
            affine.add(n)
        elif n.op in LINEAR_OPS and all(a in affine for a in n.args):
            affine.add(n)
        elif n.op in ("mul", "div") and all(a in affine for a in n.args):
            # affine × constant stays affine; a product of two varying terms does not
            if n.args[1].op in ("const", "uniform") or (n.op == "mul" and n.args[0].op in ("const", "uniform")):
                affine.add(n)
    return affine


def exactness(root: Node, point: Node, sites: Sequence[Site]) -> dict[int, bool]:
    """For each site: is its band-limited form exact (rule exact, argument affine)?"""
    affine = affine_nodes(root, point)
    table: dict[int, bool] = {}
    for s in sites:
        if s.kind != "call" or s.rule in APPROXIMATE_RULES:
            table[s.index] = s.rule == "square" and s.node.args[0] in affine
            continue
        table[s.index] = all(a in affine for a in s.node.args)
    return table
