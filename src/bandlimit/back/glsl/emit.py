"""IR → GLSL statements and functions.

A DAG becomes a straight-line function body. A node gets its own local `TYPE name = expr;`
when it is used more than once (so shared work is computed once), when the user named it
(readability), when a note must be attached to it, or when its inlined text grows long;
everything else is inlined into its single user. Leaves are never locals, except constant
arrays, which become `const` locals so that dynamic indexing has something to index.
Statements follow `topological` order, so the text is a deterministic function of the DAG;
a branch select (`ir.build.branch`) is an `if` whose block holds the nodes only its first
arm needs (`branches.py`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from bandlimit.back.glsl.branches import Group, place
from bandlimit.back.glsl.expressions import Expr, expression, literal, name_expr
from bandlimit.back.glsl.namer import Namer
from bandlimit.ir.node import Node, use_counts
from bandlimit.ir.ops import Op
from bandlimit.ir.types import Type

INLINE_LIMIT = 72  # characters of inlined text before a sub-expression gets its own line
INDENT = "    "


@dataclass(frozen=True)
class Body:
    """Statements (one per line, unindented; comments included) and each root's expression."""

    statements: tuple[str, ...]
    values: tuple[Expr, ...]


def declaration(ty: Type, name: str) -> str:
    """`float x`, `vec3 c`, `float table[4]` (the array size follows the name)."""
    if ty.is_array:
        return f"{ty.element.glsl} {name}[{ty.length}]"
    return f"{ty.glsl} {name}"


def _can_be_local(ty: Type) -> bool:
    return ty.scalar not in ("sampler2D", "void")  # opaque types cannot be assigned


def emit_body(roots: Sequence[Node], params: Mapping[Node, str],
              names: Mapping[Node, str] | None = None,
              notes: Mapping[Node, str] | None = None, namer: Namer | None = None) -> Body:
    """Statements computing `roots`; `params` binds each `input` node to its GLSL text
    (a parameter name, or an expression such as `gl_FragCoord.xy`). Uniforms read as their
    names, which the caller has reserved in `namer` with every other visible global.
    Branch selects (`ir.build.branch`) become `if`s holding their arm's own work
    (`branches.py`)."""
    writer = _Writer(roots, params, names or {}, notes or {}, namer or Namer())
    for unit in place(roots).order:
        if isinstance(unit, Group):
            writer.group(unit)
        else:
            writer.node(unit)
    return Body(tuple(writer.lines), tuple(writer.text[r] for r in roots))


class _Writer:
    """The statements of one body, node by node (`emit_body`)."""

    def __init__(self, roots: Sequence[Node], params: Mapping[Node, str],
                 names: Mapping[Node, str], notes: Mapping[Node, str], namer: Namer) -> None:
        self.params, self.names, self.notes, self.namer = params, names, notes, namer
        self.uses = use_counts(list(roots))
        self.root_set = set(roots)
        self.text: dict[Node, Expr] = {}
        self.lines: list[str] = []

    def bind(self, node: Node, expr: Expr, const: bool = False) -> Expr:
        name = self.namer.fresh(self.names.get(node))
        if node in self.notes:
            self.lines.extend(f"// {line}" for line in self.notes[node].splitlines())
        qualifier = "const " if const else ""
        self.lines.append(f"{qualifier}{declaration(node.type, name)} = {expr.text};")
        return Expr(name)

    def node(self, node: Node) -> None:
        text = self.text
        if node in self.params:
            text[node] = name_expr(self.params[node])
        elif node.op == Op.INPUT:
            raise ValueError(f"input {node.attr!r} has no parameter to read it from")
        elif node.op == Op.UNIFORM:
            text[node] = Expr(node.attr)
        elif node.op == Op.CONST:
            value = literal(node.attr, node.type)
            if node.type.is_array:
                # `uintBitsToFloat` (how inf/NaN are spelled) is no constant expression.
                finite = node.type.scalar != "float" or all(math.isfinite(v) for v in node.attr)
                value = self.bind(node, value, const=finite)
            text[node] = value
        else:
            expr = expression(node, [text[a] for a in node.args])
            if node in self.root_set:
                wanted = node in self.notes
            else:
                # `p.x` or `-a` is as cheap to repeat as to name; anything larger is shared.
                cheap = node.op in (Op.SWIZZLE, Op.NEG, Op.INDEX) and all(
                    text[a].is_atom for a in node.args)
                wanted = ((self.uses[node] > 1 and not cheap) or node in self.names
                          or node in self.notes or node.type.is_array
                          or len(expr.text) > INLINE_LIMIT)
            text[node] = self.bind(node, expr) if wanted and _can_be_local(node.type) else expr

    def group(self, group: Group) -> None:
        """`T v; if (cond) { <inner>; v = a; } else { v = b; }` for each select of the group."""
        outs = []
        for s in group.selects:
            name = self.namer.fresh(self.names.get(s))
            if s in self.notes:
                self.lines.extend(f"// {line}" for line in self.notes[s].splitlines())
            self.lines.append(f"{declaration(s.type, name)};")
            outs.append(name)
        self.lines.append(f"if ({self.text[group.cond].text}) {{")
        first = len(self.lines)
        for n in group.inner:
            self.node(n)
        self.lines[first:] = [INDENT + line for line in self.lines[first:]]
        self.lines += [f"{INDENT}{o} = {self.text[s.args[1]].text};"
                       for o, s in zip(outs, group.selects)]
        self.lines.append("} else {")
        self.lines += [f"{INDENT}{o} = {self.text[s.args[2]].text};"
                       for o, s in zip(outs, group.selects)]
        self.lines.append("}")
        for o, s in zip(outs, group.selects):
            self.text[s] = Expr(o)


def emit_function(signature: str, params: Mapping[Node, str], result: Node,
                  names: Mapping[Node, str] | None = None,
                  notes: Mapping[Node, str] | None = None, namer: Namer | None = None, *,
                  assign_to: str | None = None, prologue: Sequence[str] = ()) -> str:
    """A complete GLSL function `signature { ...; return result; }` (or `assign_to = result;`
    for `void` entry points). `namer` must already hold every global the body can see
    (uniforms, helper and function names); parameter names in `params` are reserved here.
    `prologue` statements open the body (e.g. a local that `params` refers to).
    `notes` become `// ...` comments above the statement that defines each noted node."""
    namer = namer or Namer()
    for bound in params.values():
        if bound.isidentifier():
            namer.reserve(bound)
    body = emit_body([result], params, names, notes, namer)
    final = (f"{assign_to} = {body.values[0].text};" if assign_to
             else f"return {body.values[0].text};")
    inner = "".join(f"{INDENT}{line}\n" for line in (*prologue, *body.statements, final))
    return f"{signature} {{\n{inner}}}\n"
