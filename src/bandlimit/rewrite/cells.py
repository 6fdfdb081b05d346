"""The band-limited form of a per-cell function (`analysis/cells.py`): its kernel-weighted
average over the neighbouring cells, fading to its mean where many cells share the footprint.

For one cell component `k = floor(a)` and `X ~ N(a, w²)` (`w` the footprint of `a`), with
`k₀ = floor(a)` at the pixel and `S(t) = P(X ≥ t) = Φ((a − t)/w)` (the band-limited step,
`bl_step(t, a, w)`):

    P(k = k₀ − 1 or below) = 1 − S(k₀),  P(k = k₀) = S(k₀) − S(k₀ + 1),  P(k ≥ k₀ + 1) = S(k₀ + 1)

so three evaluations of `f` per component, with weights that sum to 1 exactly; the tails beyond
the neighbours (mass below 0.3% while `w` ≤ ½ cell, 13% at `w` = 1) are lumped into them.
Components are taken as independent (the product of their weights): exact for an axis-aligned
footprint, an approximation for a rotated one. Where the widest component's `w` reaches
`FADE_START` cells the average blends linearly into `f`'s mean over random cells (reached at
`FADE_END`), the limit of the average over the many cells a wide footprint covers; without a
measurable mean (`cells.mean` is None) the three-cell average stays. The site's coefficient
scales `w`.
"""

from __future__ import annotations

import itertools

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.cells import CellFunction, mean
from bandlimit.ir import Node
from bandlimit.ir.node import unvisited
from bandlimit.rewrite.context import RewriteContext

# measured on a random colour per tile and per stripe (tests/test_cells.py) at 256², training
# views: (0.5, 2) 0.049 / 0.051, (1, 3) 0.045 / 0.042, (0.3, 1.2) 0.067 / 0.088 L2; on four
# corpus shaders (64²) (0.5, 2) was better on three, by 0.004-0.012 (docs/compiler.md)
FADE_START = 1.0
FADE_END = 3.0


def _weights(lim: RewriteContext, site: Site, cell: Node
             ) -> tuple[Node, list[list[Node]], list[Node]]:
    """The pixel's cell `k₀` of one `floor(a)` node and, per component, the weights of the
    cells k₀ − 1, k₀, k₀ + 1 and the width of `a` (which the fade reads)."""
    a = cell.args[0]
    a_new = lim.rewritten(a)
    k0 = ir.call("floor", [a_new])
    one = ir.const(1.0, a.type)
    w = lim.width(a, site)
    below = lim.helper("step", a.type, [k0, a_new], w, ir.sub(a_new, k0))
    above = lim.helper("step", a.type, [ir.add(k0, one), a_new], w, ir.sub(a_new, k0))
    per: list[list[Node]] = []
    widths: list[Node] = []
    for i in range(a.type.components):
        s0 = ir.component(below, i) if a.type.is_vector else below
        s1 = ir.component(above, i) if a.type.is_vector else above
        per.append([ir.sub(ir.fconst(1.0), s0), ir.sub(s0, s1), s1])
        widths.append(ir.component(w, i) if w.type.is_vector else w)
    return k0, per, widths


def _at(fn: CellFunction, cells: dict[Node, Node]) -> Node:
    """`fn`'s value with each cell id replaced (`cells`: original floor node → new cell)."""
    new = dict(cells)
    for n in unvisited(fn.node, new):
        args = tuple(new[a] for a in n.args)
        new[n] = n if args == n.args else Node(n.op, n.type, args, n.attr)
    return new[fn.node]


def cell_average(lim: RewriteContext, site: Site, fn: CellFunction) -> Node:
    """Σ over the neighbouring cells of P(cell) · f(cell), faded to f's mean when wide."""
    centres: list[Node] = []
    weights: list[list[Node]] = []  # per component, over the offsets −1, 0, 1
    slots: list[tuple[int, int]] = []  # (cell index, component) of each weight row
    widths: list[Node] = []
    for j, cell in enumerate(fn.cells):
        k0, per, cell_widths = _weights(lim, site, cell)
        centres.append(k0)
        weights += per
        widths += cell_widths
        slots += [(j, i) for i in range(len(per))]
    total: Node | None = None
    for offsets in itertools.product((-1.0, 0.0, 1.0), repeat=len(weights)):
        moved = [list(offsets[k] for k, (j, _) in enumerate(slots) if j == c)
                 for c in range(len(fn.cells))]
        cells = {cell: ir.add(centres[c], ir.const(tuple(moved[c]) if cell.type.is_vector
                                                   else moved[c][0], cell.type))
                 for c, cell in enumerate(fn.cells)}
        weight = weights[0][int(offsets[0]) + 1]
        for k in range(1, len(weights)):
            weight = ir.mul(weight, weights[k][int(offsets[k]) + 1])
        term = ir.mul(weight, _at(fn, cells))
        total = term if total is None else ir.add(total, term)
    assert total is not None
    m = mean(fn)
    if m is None:
        return total
    average = ir.const(m if len(m) > 1 else m[0], fn.node.type)
    widest = widths[0]
    for w in widths[1:]:
        widest = ir.call("max", [widest, w])
    fade = ir.call("clamp", [ir.div(ir.sub(ir.fconst(FADE_END), widest),
                                    ir.fconst(FADE_END - FADE_START)),
                             ir.fconst(0.0), ir.fconst(1.0)])
    return ir.call("mix", [average, total, fade if fn.node.type.is_scalar
                           else ir.construct(fn.node.type, [fade])])
