"""GLSL type names and qualifiers from the tree, and the lowering's shared context."""

from __future__ import annotations

from bandlimit.diagnostics import BandlimitError, Diagnostic, Span
from bandlimit.front.glsl.parse import TSNode, span_of
from bandlimit.front.glsl.preprocess import Preprocessed
from bandlimit.front.glsl.values import ArrayT, FType, StructT
from bandlimit.ir import Node, Type, parse_type_name
from bandlimit.ir.program import InlinedCall

TYPES_HINT = ("supported types: float int uint bool, vec2-4 ivec2-4 uvec2-4 bvec2-4, mat2-4 and "
              "matCxR, sampler2D (uniforms), structs, and one-dimensional arrays of these")
MAX_ARRAY = 4096
# Levels of nesting the lowering follows recursively (an expression inside a call, `?:` or
# operator, a statement inside a block, `if` or loop, an inlined function's body), counted
# together; past it a diagnostic points at the node (issue 17: RecursionError on deep input).
# A long flat sum, `a + b + c + ...`, and parentheses do not nest: they are lowered in a loop.
MAX_NESTING = 4000
NESTING_HINT = ("split the expression with local variables, or flatten the nested blocks, "
                "`else if` chains or calls")


def named_children(node: TSNode) -> list[TSNode]:
    return [c for c in node.children if c.is_named and c.type != "comment"]


def text(node: TSNode) -> str:
    return node.text.decode("ascii") if node.text is not None else ""


class LowerContext:
    """What every lowering stage shares: the source map, struct types, diagnostics."""

    def __init__(self, pp: Preprocessed) -> None:
        self.pp = pp
        self.structs: dict[str, StructT] = {}
        self.spans: dict[Node, Span] = {}
        self.calls: dict[Node, InlinedCall] = {}  # result of an inlined user call -> the call
        self.pure_spans: list[tuple[int, int]] = []  # byte ranges known to have no effects
        self.depth = 0  # the current nesting (`MAX_NESTING`)

    def span(self, node: TSNode) -> Span:
        return span_of(self.pp, node)

    def error(self, node: TSNode, message: str, hint: str | None = None) -> BandlimitError:
        return BandlimitError([Diagnostic(message, self.span(node), hint)])

    def too_deep(self, node: TSNode) -> BandlimitError:
        return self.error(node, f"the shader nests too deeply here (limit {MAX_NESTING} levels "
                          "of expressions, statements and inlined calls)", NESTING_HINT)

    def const_int(self, node: TSNode) -> int:
        """The value of a constant integer expression (array sizes)."""
        raise NotImplementedError

    # -- types ---------------------------------------------------------------------------

    def qualifiers(self, node: TSNode | None) -> list[str]:
        """The storage and parameter qualifiers (`const`, `uniform`, `in`, `out`, `inout`, ...)
        of a `type` or `parameter_declaration` node; precision and layout are dropped."""
        if node is None:
            return []
        quals: list[str] = []
        for child in node.children:
            if child.type == "type_qualifier":
                for q in child.children:
                    if q.type in ("storage_qualifier", "interpolation_qualifier",
                                  "invariant_qualifier", "precise_qualifier"):
                        quals.append(text(q))
        return quals

    def base_type(self, spec: TSNode) -> FType:
        """The type of a `type_specifier` node (with its own array specifiers)."""
        first = spec.children[0] if spec.children else spec
        t: FType
        if first.type == "struct_specifier":
            t = self.struct_type(first)
        elif first.type == "type_identifier":
            name = text(first)
            if name not in self.structs:
                raise self.error(first, f"unknown type '{name}'", TYPES_HINT)
            t = self.structs[name]
        else:
            name = text(first)
            parsed = parse_type_name(name)
            if parsed is None or name == "void":
                if name == "void":
                    raise self.error(first, "'void' is not a value type", TYPES_HINT)
                raise self.error(first, f"type '{name}' is not supported", TYPES_HINT)
            t = parsed
        return self.with_arrays(t, [c for c in spec.children if c.type == "array_specifier"])

    def with_arrays(self, t: FType, specs: list[TSNode], sizes: list[int] | None = None) -> FType:
        """`t` with array specifiers `[N]` applied (an empty `[]` takes `sizes`)."""
        for k, spec in enumerate(specs):
            if isinstance(t, ArrayT):
                raise self.error(spec, "arrays of arrays are not supported", TYPES_HINT)
            size_nodes = named_children(spec)
            if not size_nodes:
                if sizes is None or k >= len(sizes):
                    raise self.error(spec, "an array needs a size here",
                                     "write the size, e.g. float a[4]")
                n = sizes[k]
            else:
                n = self.const_int(size_nodes[0])
            if not 0 < n <= MAX_ARRAY:
                raise self.error(spec, f"array size {n} is out of range",
                                 f"array sizes from 1 to {MAX_ARRAY} are supported")
            t = ArrayT(t, n)
        return t

    def type_of_type_node(self, type_node: TSNode) -> FType:
        """The type of a `type` node (qualifiers, then a `type_specifier`)."""
        spec = next((c for c in type_node.children if c.type == "type_specifier"), None)
        if spec is None:
            raise self.error(type_node, "missing type", TYPES_HINT)
        return self.base_type(spec)

    def struct_type(self, node: TSNode) -> StructT:
        """Define (or look up) the struct of a `struct_specifier`."""
        name_node = node.child_by_field_name("name")
        body = next((c for c in node.children if c.type == "field_declaration_list"), None)
        if body is None:
            name = text(name_node) if name_node else ""
            if name not in self.structs:
                raise self.error(node, f"unknown struct '{name}'", TYPES_HINT)
            return self.structs[name]
        fields: list[tuple[str, FType]] = []
        for decl in named_children(body):
            if decl.type != "field_declaration":
                continue
            spec = next(c for c in decl.children if c.type == "type_specifier")
            base = self.base_type(spec)
            for fd in (c for c in decl.children if c.type == "field_declarator_list"):
                for f in named_children(fd):
                    fname = f.child_by_field_name("name")
                    assert fname is not None
                    ftype = self.with_arrays(base,
                                             [c for c in f.children if c.type == "array_specifier"])
                    if ftype == Type("sampler2D"):
                        raise self.error(f, "samplers inside structs are not supported", TYPES_HINT)
                    fields.append((text(fname), ftype))
        name = text(name_node) if name_node else f"_anon{len(self.structs)}"
        if name in self.structs and self.structs[name].fields != tuple(fields):
            raise self.error(node, f"struct '{name}' is defined twice", TYPES_HINT)
        struct = StructT(name, tuple(fields))
        self.structs[name] = struct
        return struct
