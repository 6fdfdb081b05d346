"""Which components of the spatial input each node depends on (a side table).

Used to tell constant from varying sub-expressions (a site whose argument does not vary has
nothing to band-limit) and to find products of factors over disjoint input dimensions, which
the Gaussian kernel factors over exactly when it is axis-aligned (the paper's §3.1).
"""

from __future__ import annotations

from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op

Dependence = frozenset[int]
NONE: Dependence = frozenset()


def input_dependence(root: Node, point: Node) -> dict[Node, Dependence]:
    """For every node under `root`: the set of components of `point` it reads."""
    table: dict[Node, Dependence] = {}
    everything = frozenset(range(point.type.n))
    for n in topological(root):
        if n is point:
            table[n] = everything
        elif n.op == Op.SWIZZLE and n.args[0] is point:
            table[n] = frozenset(n.attr)
        elif not n.args:
            table[n] = NONE
        else:
            deps: set[int] = set()
            for a in n.args:
                deps |= table[a]
            table[n] = frozenset(deps)
    return table
