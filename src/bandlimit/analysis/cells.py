"""Per-cell functions: values that are constant on the cells of a `floor` lattice (issue 14,
item 1: "a per-cell function becomes the kernel-weighted average over the neighbouring cells").

A random colour per tile (`hash(floor(p * 8.0))`), a per-cell threshold, a brick's shade: a
value `f(floor(a))` that depends on the spatial input only through the cell id `floor(a)` of a
varying `a`. The value structure (`value_structure.py`) calls it piecewise constant; smoothing
inside it is wrong (a band-limited cell id hashes to garbage), and leaving it alone aliases at
every cell border. Its exact Gaussian average is `Σ_k P(floor(X) = k) · f(k)`, `X ~ N(a, w²)`;
`rewrite/cells.py` builds it over the cells next to the pixel's.

A *cell function* here is a maximal such sub-expression: float-valued, varying, piecewise
constant, whose every path to the input passes through a `floor` of a non-piecewise value
(its `cells`), with at most `MAX_COMPONENTS` cell components in all (3 cells per component:
9 evaluations of `f` in 2D) and at most `MAX_NODES` nodes above the cells (the cost of one
evaluation), and which meets no position inside its cell on the way to the output
(`_mixed_within_cells`). Anything else that makes a piecewise value from a varying one (a
comparison, `step`, `ceil` of a varying value) is not a cell id this rule knows: such a value
is left alone. `mean` samples `f` over random cells (numpy, `numeric.py`), where `f` can be
evaluated, for the fade to the mean under wide footprints.
"""

from __future__ import annotations

import functools
from collections.abc import Collection
from dataclasses import dataclass

from bandlimit.analysis.value_structure import Structure, ValueStructure
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op

MAX_COMPONENTS = 2
MAX_NODES = 160


@dataclass(frozen=True)
class CellFunction:
    node: Node  # the per-cell value
    cells: tuple[Node, ...]  # the `floor(a)` nodes it reads, `a` not piecewise

    @property
    def components(self) -> int:
        return sum(c.type.components for c in self.cells)


def _is_cell(n: Node, structure: ValueStructure) -> bool:
    return (n.op == Op.CALL and n.attr == "floor" and n.type.scalar == "float"
            and structure.of(n.args[0]) > Structure.PIECEWISE)


def _slice(node: Node, structure: ValueStructure) -> tuple[list[Node], list[Node]] | None:
    """The nodes above the cells (node included) and the cells, or None when a path reaches the
    input through anything but a `floor` cell id."""
    above: list[Node] = []
    cells: list[Node] = []
    seen: set[Node] = set()
    stack = [node]
    while stack:
        n = stack.pop()
        if n in seen:
            continue
        seen.add(n)
        if _is_cell(n, structure):
            cells.append(n)
            continue
        kind = structure.of(n)
        if kind == Structure.UNIFORM:
            continue
        if kind > Structure.PIECEWISE:  # the input itself is general
            return None
        above.append(n)
        if len(above) > MAX_NODES:
            return None
        stack.extend(n.args)
    return above, cells


def cell_functions(root: Node, structure: ValueStructure, sites: Collection[Node],
                   inside: Collection[Node] = ()) -> list[CellFunction]:
    """The maximal cell functions under `root` that contain none of `sites` (a checker's
    pattern site keeps its exact form; a `floor` that is a site of its own is no cell id) and
    are not a bare cell id (`floor`'s own rule), nor `inside` a noise or Gabor site."""
    order = topological(root)
    position = {n: i for i, n in enumerate(order)}
    general_user = {root}
    for n in order:
        if structure.of(n) > Structure.PIECEWISE:
            general_user.update(n.args)
    out: list[CellFunction] = []
    for n in order:
        if (n not in general_user or n.type.scalar != "float" or n.type.is_matrix
                or n.type.is_array or structure.of(n) not in (Structure.INTEGER,
                                                               Structure.PIECEWISE)
                or _is_cell(n, structure)):
            continue
        found = _slice(n, structure)
        if found is None:
            continue
        above, cells = found
        fn = CellFunction(n, tuple(sorted(cells, key=position.__getitem__)))  # distinct: `seen`
        if (fn.cells and fn.components <= MAX_COMPONENTS
                and n not in inside and not any(a in sites for a in (*above, *cells))):
            out.append(fn)
    mixed = _mixed_within_cells(order, out, structure)
    return [f for f in out if f.node not in mixed]


def _mixed_within_cells(order: list[Node], functions: list[CellFunction],
                        structure: ValueStructure) -> set[Node]:
    """The functions whose value meets a position inside its cell on the way to the output: a
    node that depends both on a cell id `floor(a)` and on `a` (or a part of it) other than
    through it (value noise's corners interpolated by `fract(a)`, a Voronoi point's offset
    `a − centre`, a truchet tile's orientation choosing its arcs). The per-cell value is then
    an ingredient of a pattern inside the cell, and its own average is not the average of what
    is drawn. (A tile colour times a gradient in `p.y` is no such mix: `p.y` does not pass
    through `a`.)"""
    if not functions:
        return set()
    nodes = {f.node for f in functions}
    carries: dict[Node, set[Node]] = {}
    for n in order:
        here = {c for a in n.args for c in carries.get(a, ())}
        if n in nodes:
            here.add(n)
        if here:
            carries[n] = here
    mixed: set[Node] = set()
    for cell in {c for f in functions for c in f.cells}:
        # `a` and what it is made of (simplex noise skews `v` into `a = v + dot(v, C.yy)` and
        # measures `v − floor(a)`), but neither the input below `a` (other uses of `p` are no
        # position inside this lattice's cells) nor another lattice's cell id in it (a row's
        # offset, `floor(p.x + hash(floor(p.y)))`)
        direct = _general_below(cell.args[0], structure)
        via: set[Node] = {cell}
        for n in order:
            if n is cell:
                continue
            if structure.of(n) > Structure.PIECEWISE and any(a in direct for a in n.args):
                direct.add(n)
            if any(a in via for a in n.args):
                via.add(n)
        users = {f.node for f in functions if cell in f.cells}
        for n in direct & via:
            mixed |= carries.get(n, set()) & users
    return mixed


def _general_below(a: Node, structure: ValueStructure) -> set[Node]:
    """`a` and the non-leaf nodes it is made of, down to the first piecewise-constant ones."""
    out, stack = {a}, [a]
    while stack:
        for b in stack.pop().args:
            if b.args and b not in out and structure.of(b) > Structure.PIECEWISE:
                out.add(b)
                stack.append(b)
    return out


@functools.lru_cache(maxsize=256)
def _mean(node: Node, cells: tuple[Node, ...]) -> tuple[float, ...] | None:
    import numpy as np

    from bandlimit.analysis.numeric import Unsupported, evaluate

    rng = np.random.default_rng(2024)
    points = 4096
    bindings = {c: rng.integers(-4096, 4096, size=(points, c.type.components)).astype(np.float32)
                for c in cells}
    try:
        with np.errstate(all="ignore"):
            values = np.asarray(evaluate(node, bindings), dtype=np.float64)
    except Unsupported:
        return None
    if not np.all(np.isfinite(values)):
        return None
    return tuple(float(v) for v in values.reshape(points, -1).mean(axis=0))


def mean(fn: CellFunction) -> tuple[float, ...] | None:
    """The mean of the per-cell value over random cells (one per component), or None when it
    cannot be evaluated in numpy (an unsupported op, a uniform)."""
    return _mean(fn.node, fn.cells)
