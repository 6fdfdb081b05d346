"""Well-formedness of an IR DAG; tests run it after every pass."""

from __future__ import annotations

from bandlimit.ir.node import Node, topological
from bandlimit.ir.ops import ALL_OPS, LEAF_OPS, IRTypeError, Op, infer_type
from bandlimit.ir.program import Program


class IRVerifyError(AssertionError):
    """A node that breaks an IR invariant."""


def verify_node(node: Node) -> None:
    if node.op not in ALL_OPS:
        raise IRVerifyError(f"unknown op {node.op!r}")
    if node.op in LEAF_OPS:
        if node.args:
            raise IRVerifyError(f"{node.op} node with arguments")
        if node.op == Op.CONST:
            if not isinstance(node.attr, tuple) or len(node.attr) != node.type.components:
                raise IRVerifyError(f"constant {node.attr!r} does not fit {node.type}")
        elif not isinstance(node.attr, str) or not node.attr:
            raise IRVerifyError(f"{node.op} node without a name")
        return
    if node.op == Op.CONSTRUCT:
        have = sum(a.type.components for a in node.args)
        need = node.type.components
        single = len(node.args) == 1 and (node.args[0].type.is_scalar
                                          or (node.type.is_matrix and node.args[0].type.is_matrix))
        if not node.args or (have < need and not single):
            raise IRVerifyError(f"constructor of {node.type} from {have} components")
        return
    if node.op == Op.HELPER:
        if not isinstance(node.attr, str) or not node.attr.startswith("bl_"):
            raise IRVerifyError(f"helper {node.attr!r} is not a bl_ helper")
        return
    try:
        ty = infer_type(node.op, tuple(a.type for a in node.args), node.attr)
    except (IRTypeError, ValueError) as exc:
        raise IRVerifyError(f"{node!r}: {exc}") from exc
    if ty != node.type:
        raise IRVerifyError(f"{node!r} should have type {ty}")


def verify(program_or_node: Program | Node) -> None:
    """Raise `IRVerifyError` unless every node is well-formed and typed by its op's rule."""
    if isinstance(program_or_node, Program):
        prog = program_or_node
        if prog.result.type != prog.entry.result_type:
            raise IRVerifyError(f"result is {prog.result.type}, entry returns "
                                f"{prog.entry.result_type}")
        root = prog.result
    else:
        root = program_or_node
    for node in topological(root):
        verify_node(node)
