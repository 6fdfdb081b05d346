"""The tree of a generated random program (`bench/programs.py`) and its GLSL text.

One record, `Node`, serves expressions, statements and declarations (kind names below), so one
walk serves printing here and reduction in `bench/fuzzing.py`.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Node:
    """One node of a generated program. Expressions have a GLSL `type`; `text` is the
    operator, function, variable, literal or swizzle; statements and declarations use the
    same record (kind names below), so one tree walk serves printing and reduction."""

    kind: str
    type: str = ""
    text: str = ""
    kids: tuple[Node, ...] = ()


def leaf(type_: str, text: str) -> Node:
    return Node("leaf", type_, text)


def call(name: str, type_: str, *args: Node) -> Node:
    return Node("call", type_, name, args)


def binary(op: str, type_: str, a: Node, b: Node) -> Node:
    return Node("bin", type_, op, (a, b))


def literal(type_: str, value: float = 0.0) -> Node:
    """A constant of `type_` (the reducer's replacement for a sub-tree)."""
    text = float_text(value)
    if type_ == "float":
        return leaf("float", text)
    if type_ == "bool":
        return leaf("bool", "true" if value else "false")
    return leaf(type_, f"{type_}({text})")


def float_text(x: float) -> str:
    text = f"{x:.3f}".rstrip("0")
    return text + "0" if text.endswith(".") else text


# ---- printing ------------------------------------------------------------------------------

def expression_text(n: Node) -> str:
    if n.kind == "leaf":
        return n.text
    args = [expression_text(k) for k in n.kids]
    if n.kind == "call":
        return f"{n.text}({', '.join(args)})"
    if n.kind in ("bin", "cmp", "logic"):
        return f"({args[0]} {n.text} {args[1]})"
    if n.kind == "neg":
        return f"(-{args[0]})" if not args[0].startswith("-") else f"(-({args[0]}))"
    if n.kind == "swz":
        inner = args[0] if n.kids[0].kind in ("leaf", "call") else f"({args[0]})"
        return f"{inner}.{n.text}"
    if n.kind == "sel":
        return f"({args[0]} ? {args[1]} : {args[2]})"
    raise ValueError(f"not an expression: {n.kind}")


def _statement_lines(n: Node, indent: str) -> list[str]:
    if n.kind == "block":
        return [line for s in n.kids for line in _statement_lines(s, indent)]
    if n.kind in ("decl", "cdecl"):
        const = "const " if n.kind == "cdecl" else ""
        return [f"{indent}{const}{n.type} {n.text} = {expression_text(n.kids[0])};"]
    if n.kind == "declv":
        return [f"{indent}{n.type} {n.text};"]
    if n.kind == "assign":
        return [f"{indent}{n.text} {expression_text(n.kids[0])};"]
    if n.kind == "expr":
        return [f"{indent}{expression_text(n.kids[0])};"]
    if n.kind == "return":
        return [f"{indent}return {expression_text(n.kids[0])};"]
    inner = indent + "    "
    if n.kind == "for":
        count = expression_text(n.kids[0])
        head = f"{indent}for (int {n.text} = 0; {n.text} < {count}; {n.text}++) {{"
        return [head, *_statement_lines(n.kids[1], inner), f"{indent}}}"]
    if n.kind == "if":
        lines = [f"{indent}if {expression_text(n.kids[0])} {{", *_statement_lines(n.kids[1], inner)]
        if n.kids[2].kids:
            lines += [f"{indent}}} else {{", *_statement_lines(n.kids[2], inner)]
        return [*lines, f"{indent}}}"]
    raise ValueError(f"not a statement: {n.kind}")


def program_text(program: Node) -> str:
    """GLSL source of a `program` node: its globals and functions in order."""
    out: list[str] = []
    for top in program.kids:
        if top.kind == "uniform":
            out.append(f"uniform {top.type} {top.text};")
        elif top.kind == "cdecl":
            out.append(f"const {top.type} {top.text} = {expression_text(top.kids[0])};")
        else:  # func: kids = (params leaf, body block)
            out.append(f"{top.type} {top.text}({top.kids[0].text}) {{")
            out += _statement_lines(top.kids[1], "    ")
            out.append("}")
        out.append("") if top.kind == "func" else None
    return "\n".join(out).rstrip() + "\n"
