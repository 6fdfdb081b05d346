"""Deciding when an unrolled loop ends, from the paths still inside it.

After a data-dependent `break` or `return`, later writes are masked: a counter declared
outside the loop becomes `select(!broken, i + 1, i)`, no longer a constant, although on every
path that is still looping it is one. The loop's exit is therefore folded under the
assumption that the current path has not broken, returned, skipped its case, or continued an
enclosing loop: those flag values are replaced by `false` and the expression re-folded. Paths
that did leave are masked anyway, so whatever the folded condition says is right for them too.
(The current loop's own `continue` flag is not assumed false: continued paths keep looping.)
"""

from __future__ import annotations

from bandlimit.front.glsl.scope import FALSE, TRUE, land, lor
from bandlimit.ir import Node, call, construct, index, select, swizzle
from bandlimit.ir.build import BINARY_OPS, binary, unary
from bandlimit.ir.ops import UNARY_OPS, Op

_LEAVES = ("const", "input", "uniform")


class _OverBudget(Exception):
    pass


def _rebuilt(node: Node, args: tuple[Node, ...]) -> Node:
    """`node` over new arguments, through the folding builders."""
    op = node.op
    if op in UNARY_OPS:
        return unary(op, args[0])
    if op in BINARY_OPS:
        return binary(op, args[0], args[1])
    if op == Op.SELECT:
        return select(*args)
    if op == Op.SWIZZLE:
        return swizzle(args[0], node.attr)
    if op == Op.CONSTRUCT:
        return construct(node.type, args)
    if op == Op.INDEX:
        return index(args[0], args[1])
    if op == Op.CALL:
        return call(node.attr, args)
    return Node(op, node.type, args, node.attr)


class ExitFolder:
    """Folds expressions of one loop with its leaving flags assumed false. Constant results
    are kept: assuming more flags false never changes a result that is already constant."""

    def __init__(self) -> None:
        self.flags: set[Node] = set()
        self.constants: dict[Node, Node] = {}

    def assume_false(self, flag: Node) -> None:
        if flag.op != Op.CONST:
            self.flags.add(flag)

    def fold(self, node: Node, budget: int = 256) -> Node:
        """`node` re-folded (visiting at most `budget` nodes; otherwise `node` itself)."""
        memo: dict[Node, Node] = {}
        visits = 0

        def go(n: Node) -> Node:
            nonlocal visits
            if n.op in _LEAVES:
                return n
            if n in self.flags:
                return FALSE
            done = self.constants.get(n) or memo.get(n)
            if done is not None:
                return done
            visits += 1
            if visits > budget:
                raise _OverBudget
            if n.op == Op.SELECT:
                c = go(n.args[0])
                out = go(n.args[1] if c.attr[0] else n.args[2]) if c.op == Op.CONST else \
                    _rebuilt(n, (c, go(n.args[1]), go(n.args[2])))
            elif n.op in (Op.AND, Op.OR):
                a = go(n.args[0])
                decisive = n.op == Op.OR  # or: true decides; and: false decides
                if a.op == Op.CONST and bool(a.attr[0]) == decisive:
                    out = TRUE if decisive else FALSE
                else:
                    b = go(n.args[1])
                    out = lor(a, b) if decisive else land(a, b)
            else:
                args = tuple(go(a) for a in n.args)
                out = n if args == n.args else _rebuilt(n, args)
            memo[n] = out
            if out.op == Op.CONST:
                self.constants[n] = out
            return out

        try:
            return go(node)
        except _OverBudget:
            return node
