"""Where the nodes of a body go when some `select`s are real branches (`ir.build.branch`).

A `select` marked `branch` is written as `if (cond) { ...; v = a; } else { v = b; }`, and the
nodes that only its `a` arm needs are computed inside the `if`: where `cond` is false (a faded
octave of an fBm, `rewrite/noise.py`) that work is skipped, not computed and discarded as
`cond ? a : b` does. Branches with one condition node share one `if` (an octave's value and
its two footprint slopes fade together).

`place(roots)` decides, for each node, whether it runs unconditionally or inside the `if` of
one condition:

1. *unconditional*: what the roots reach without entering a branch's `a` arm (a branch's
   condition and its `b` arm are unconditional);
2. each condition's *guarded* nodes: what its arms reach that is not unconditional;
3. a node two conditions' arms both need is made unconditional (with what it reaches), and
   2–3 repeat until no node is shared;
4. the `if`s are ordered among the unconditional nodes; a condition whose `if` would have to
   come both before and after some node (its value feeds its own arm) is dropped — its selects
   become ordinary `?:` — and the placement starts again.

Branch selects reached only inside another `if` are ordinary selects there.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from bandlimit.ir.build import BRANCH
from bandlimit.ir.node import Node, topological
from bandlimit.ir.ops import Op


def is_branch(node: Node) -> bool:
    return node.op == Op.SELECT and node.attr == BRANCH


@dataclass(frozen=True)
class Group:
    """One `if`: its condition, the selects it sets, and the nodes it computes (in order)."""

    cond: Node
    selects: tuple[Node, ...]
    inner: tuple[Node, ...]


@dataclass(frozen=True)
class Placement:
    """The unconditional nodes in emission order, with each `if` as one entry among them."""

    order: tuple[Node | Group, ...]


def _reach(starts: Sequence[Node], stop: set[Node], active: set[Node]) -> list[Node]:
    """Nodes reachable from `starts` not through `stop`, arguments first; an active branch
    is entered by its condition and `b` arm only."""
    seen: set[Node] = set()
    out: list[Node] = []
    stack: list[tuple[Node, bool]] = [(s, False) for s in reversed(starts)]
    while stack:
        node, done = stack.pop()
        if done:
            out.append(node)
            continue
        if node in seen or node in stop:
            continue
        seen.add(node)
        stack.append((node, True))
        args = (node.args[0], node.args[2]) if node in active else node.args
        stack.extend((a, False) for a in reversed(args))
    return out


def _guarded(uncond: set[Node], active: set[Node]) -> dict[Node, list[Node]]:
    """Each condition's guarded nodes (step 2), arguments first."""
    arms: dict[Node, list[Node]] = {}
    for s in active:
        if s in uncond:
            arms.setdefault(s.args[0], []).append(s.args[1])
    return {c: [n for n in _reach(a, uncond, set()) if n not in uncond]
            for c, a in arms.items()}


def _split(roots: Sequence[Node], active: set[Node]) -> tuple[list[Node], dict[Node, list[Node]]]:
    """Steps 1–3: the unconditional nodes (arguments first) and each condition's nodes."""
    uncond_list = _reach(roots, set(), active)
    while True:
        uncond = set(uncond_list)
        guarded = _guarded(uncond, active)
        position = {n: i for i, n in enumerate(uncond_list)}
        owner: dict[Node, Node] = {}
        shared: list[Node] = []
        for cond in sorted(guarded, key=position.__getitem__):
            for n in guarded[cond]:
                if owner.setdefault(n, cond) is not cond and n not in shared:
                    shared.append(n)
        if not shared:
            return uncond_list, guarded
        uncond_list += [n for n in _reach(shared, uncond, active) if n not in uncond]


def _order(roots: Sequence[Node], uncond: list[Node], guarded: dict[Node, list[Node]],
           active: set[Node]) -> tuple[list[Node | Group], Node | None]:
    """Step 4: a dependency order of the unconditional nodes and the `if`s, or the condition
    of an `if` that closes a cycle."""
    uset = set(uncond)
    selects: dict[Node, list[Node]] = {}
    for n in uncond:
        if n in active:
            selects.setdefault(n.args[0], []).append(n)
    groups = {c: Group(c, tuple(s), tuple(guarded.get(c, ()))) for c, s in selects.items()}

    def needs(unit: Node | Group) -> list[Node | Group]:
        if isinstance(unit, Group):
            inside = set(unit.inner)
            used = [unit.cond] + [a for s in unit.selects for a in s.args[1:]]
            used += [a for n in unit.inner for a in n.args]
            return [a for a in dict.fromkeys(used) if a in uset and a not in inside]
        if unit in active:
            return [groups[unit.args[0]]]
        return [a for a in unit.args if a in uset]

    order: list[Node | Group] = []
    state: dict[int, int] = {}  # id(unit) -> 1 on the stack, 2 done
    for root in roots:
        stack: list[tuple[Node | Group, int]] = [(root, 0)]
        while stack:
            unit, i = stack.pop()
            if i == 0:
                if state.get(id(unit)) == 2:
                    continue
                state[id(unit)] = 1
            deps = needs(unit)
            if i < len(deps):
                stack.append((unit, i + 1))
                nxt = deps[i]
                if state.get(id(nxt)) == 1:  # a cycle: through a group's own output
                    start = next(k for k, (u, _) in enumerate(stack) if u is nxt)
                    cycle = [u for u, _ in stack[start:] if isinstance(u, Group)]
                    return [], cycle[0].cond
                if state.get(id(nxt)) != 2:
                    stack.append((nxt, 0))
                continue
            state[id(unit)] = 2
            if isinstance(unit, Group) or unit not in active:
                order.append(unit)
    return order, None


def place(roots: Sequence[Node]) -> Placement:
    """Where every node reachable from `roots` is computed (module docstring)."""
    active = {n for n in topological(list(roots)) if is_branch(n) and not n.type.is_array}
    while True:
        uncond, guarded = _split(roots, active)
        order, cyclic = _order(roots, uncond, guarded, active)
        if cyclic is None:
            return Placement(tuple(order))
        active = {s for s in active if s.args[0] is not cyclic}
