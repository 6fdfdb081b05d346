"""A stable, diffable text dump of an IR DAG (golden tests compare these)."""

from __future__ import annotations

from collections.abc import Mapping

from bandlimit.ir.node import Node, topological
from bandlimit.ir.ops import Op
from bandlimit.ir.program import Program


def _attr_text(node: Node) -> str:
    if node.attr is None:
        return ""
    if node.op == Op.CONST:
        return " " + ", ".join(repr(v) for v in node.attr)
    if node.op == Op.SWIZZLE:
        return " ." + "".join("xyzw"[i] for i in node.attr)
    return f" {node.attr}"


def dump_node(root: Node, names: Mapping[Node, str] | None = None,
              notes: Mapping[Node, str] | None = None) -> str:
    """One line per node, arguments first: `%3 = call floor %2 : float  ; name`."""
    ids: dict[Node, int] = {}
    lines = []
    for node in topological(root):
        ids[node] = len(ids)
        args = "".join(f" %{ids[a]}" for a in node.args)
        line = f"%{ids[node]} = {node.op}{_attr_text(node)}{args} : {node.type}"
        extra = [s for s in ((names or {}).get(node), (notes or {}).get(node)) if s]
        if extra:
            line += "  ; " + "; ".join(extra)
        lines.append(line)
    lines.append(f"result %{ids[root]}")
    return "\n".join(lines) + "\n"


def dump(program: Program, notes: Mapping[Node, str] | None = None) -> str:
    e = program.entry
    head = f"entry {e.kind} {e.name}({e.param}) -> {e.result_type}\n"
    uniforms = "".join(f"uniform {u.type} {u.name}\n" for u in program.uniforms)
    return head + uniforms + dump_node(program.result, program.names, notes)
