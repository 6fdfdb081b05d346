"""The hash-consed expression node.

`Node(op, type, args, attr)` is immutable and interned: building the same (op, type, args, attr)
twice returns the same object, so `is` is structural equality, nodes are cheap dictionary keys
(identity hash) and equal sub-expressions are shared. Spans and names live in side tables
(`Program.spans`, `Program.names`), never in the node.
"""

from __future__ import annotations

import math
import struct
import weakref
from collections.abc import Callable, Container, Iterator, Sequence
from typing import Any

from bandlimit.ir.ops import ALL_OPS, Op
from bandlimit.ir.types import Type


class _InternRef(weakref.ref["Node"]):
    """A weak reference to an interned node that knows its key (to drop it when the node dies)."""

    __slots__ = ("key",)
    key: tuple[Any, ...]


# key -> weak reference: a node lives as long as someone holds it. (A plain dict of these
# refs; `WeakValueDictionary` does the same in Python-level code, a third slower per node.)
_interned: dict[tuple[Any, ...], _InternRef] = {}


def _forget(ref: _InternRef) -> None:
    if _interned.get(ref.key) is ref:
        del _interned[ref.key]


def _attr_key(attr: Any) -> Any:
    """A hashable key that tells apart values Python equates (0.0 and -0.0, 1 and 1.0, True
    and 1)."""
    if isinstance(attr, tuple):
        return tuple(_attr_key(a) for a in attr)
    if isinstance(attr, bool):
        return ("b", attr)
    if isinstance(attr, float):
        return ("f", struct.pack("<d", attr) if not math.isnan(attr) else b"nan")
    if isinstance(attr, int):
        return ("i", attr)
    return attr


class Node:
    """One typed, immutable expression; see `bandlimit.ir` for the ops."""

    __slots__ = ("op", "type", "args", "attr", "__weakref__")

    op: str
    type: Type
    args: tuple[Node, ...]
    attr: Any

    def __new__(cls, op: str, type: Type, args: tuple[Node, ...] = (), attr: Any = None) -> Node:
        key = (op, type, args, attr if attr is None or attr.__class__ is str else _attr_key(attr))
        ref = _interned.get(key)
        node = ref() if ref is not None else None
        if node is None:
            if op not in ALL_OPS:  # checked once per distinct node: a typo'd op fails here
                raise ValueError(f"unknown IR op {op!r} (the ops are the members of ir.ops.Op)")
            node = object.__new__(cls)
            object.__setattr__(node, "op", op)
            object.__setattr__(node, "type", type)
            object.__setattr__(node, "args", args)
            object.__setattr__(node, "attr", attr)
            ref = _InternRef(node, _forget)
            ref.key = key
            _interned[key] = ref
        return node

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("IR nodes are immutable")

    def __reduce__(self) -> tuple[Any, ...]:
        return (Node, (self.op, self.type, self.args, self.attr))

    def __repr__(self) -> str:
        extra = f" {self.attr!r}" if self.attr is not None else ""
        return f"<{self.op}{extra} : {self.type} /{len(self.args)}>"

    @property
    def is_const(self) -> bool:
        return self.op == Op.CONST


def topological(roots: Node | tuple[Node, ...] | list[Node]) -> list[Node]:
    """Every node reachable from `roots`, arguments before users, in a deterministic order
    (depth first, arguments left to right)."""
    return _post_order((roots,) if isinstance(roots, Node) else roots, ())


def unvisited(root: Node, known: Container[Node]) -> list[Node]:
    """The nodes reachable from `root` without passing through a node of `known`, arguments
    before users, in `topological`'s order: what a memoized bottom-up pass has still to do.
    (Walking all of `topological(root)` on every query makes such a pass quadratic on a long
    chain, e.g. the derivatives of each octave of a 512-octave fBm.)"""
    return [] if root in known else _post_order((root,), known)


def demanded(root: Node, known: Container[Node],
             children: Callable[[Node], Sequence[Node]]) -> list[Node]:
    """`unvisited` over the edges `children(n)` instead of the arguments: the nodes a memoized
    recursive pass that asks only those of each node would reach, callees before callers, so
    the pass can fill its memo in this order without recursing (a long sum is a deep DAG)."""
    if root in known:
        return []
    order: list[Node] = []
    seen = {root}
    stack = [(root, iter(children(root)))]
    while stack:
        node, todo = stack[-1]
        for child in todo:
            if child not in seen and child not in known:
                seen.add(child)
                stack.append((child, iter(children(child))))
                break
        else:
            stack.pop()
            order.append(node)
    return order


def _post_order(roots: tuple[Node, ...] | list[Node], known: Container[Node]) -> list[Node]:
    # An explicit stack of argument iterators: no recursion (a long sum is a deep DAG), and
    # no per-argument tuple, so that a walk costs a few set and list operations per edge.
    order: list[Node] = []
    seen: set[Node] = set()
    append = order.append
    for root in roots:
        if root in seen:
            continue
        seen.add(root)
        stack = [(root, iter(root.args))]
        while stack:
            node, args = stack[-1]
            for child in args:
                if child not in seen and child not in known:
                    seen.add(child)
                    stack.append((child, iter(child.args)))
                    break
            else:
                stack.pop()
                append(node)
    return order


def use_counts(roots: Node | tuple[Node, ...] | list[Node]) -> dict[Node, int]:
    """How many times each reachable node is used as an argument (roots count once)."""
    counts: dict[Node, int] = {}
    nodes = topological(roots)
    for node in nodes:
        counts.setdefault(node, 0)
        for arg in node.args:
            counts[arg] = counts.get(arg, 0) + 1
    for root in (roots,) if isinstance(roots, Node) else roots:
        counts[root] = counts.get(root, 0) + 1
    return counts


def rebuild(root: Node, fn: Callable[[Node, tuple[Node, ...]], Node | None]) -> Node:
    """Bottom-up rewrite: `fn(old, new_args)` returns a replacement, or None to keep the node
    (rebuilt over the new arguments). Each shared node is visited once."""
    return rebuilt_map(root, fn)[root]


def rebuilt_map(root: Node, fn: Callable[[Node, tuple[Node, ...]], Node | None]
                ) -> dict[Node, Node]:
    """`rebuild`'s map from every old node under `root` to its new node."""
    memo: dict[Node, Node] = {}
    for node in topological(root):
        new_args = tuple(memo[a] for a in node.args)
        out = fn(node, new_args)
        if out is None:
            out = node if new_args == node.args else Node(node.op, node.type, new_args, node.attr)
        memo[node] = out
    return memo


def walk(root: Node) -> Iterator[Node]:
    yield from topological(root)
