"""Function calls: constructors, built-ins (typed by `ir.builtins`), and user functions,
resolved by signature (overloading, GLSL's implicit conversions) and inlined."""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

from bandlimit.front.glsl.assign import AssignLowerer, LValue
from bandlimit.front.glsl.parse import TSNode
from bandlimit.front.glsl.typenames import named_children, text
from bandlimit.front.glsl.values import ArrayT, FType, Value, can_convert, type_of
from bandlimit.ir import INT, Node, Type, call, const, sub
from bandlimit.ir.builtins import is_builtin, resolve_builtin
from bandlimit.ir.program import InlinedCall

# GLSL 100 texture functions and their GLSL 330 names
RENAMED = {"texture2D": "texture", "texture2DLod": "textureLod", "texture2DLodEXT": "textureLod",
           "texture2DGradEXT": "textureGrad"}
# real GLSL built-ins the IR does not model: a clear "unsupported" rather than "unknown"
UNSUPPORTED_BUILTINS = frozenset({
    "outerProduct", "fma", "frexp", "ldexp", "bitCount", "bitfieldExtract", "bitfieldInsert",
    "bitfieldReverse", "findLSB", "findMSB", "packUnorm2x16", "packSnorm2x16", "packHalf2x16",
    "unpackUnorm2x16", "unpackSnorm2x16", "unpackHalf2x16", "packUnorm4x8", "packSnorm4x8",
    "unpackUnorm4x8", "unpackSnorm4x8", "uaddCarry", "usubBorrow", "umulExtended", "imulExtended",
    "textureProj", "textureOffset", "textureProjLod", "textureLodOffset", "textureGradOffset",
    "texelFetchOffset", "textureGather", "textureQueryLod", "texture2DProj", "textureCube",
    "texture3D", "dFdxFine", "dFdyFine", "dFdxCoarse", "dFdyCoarse", "fwidthFine", "fwidthCoarse",
    "interpolateAtCentroid", "interpolateAtSample", "interpolateAtOffset", "noise1", "noise2",
    "noise3", "noise4", "textureProjGrad",
})
BUILTIN_HINT = ("supported built-ins: the common, trigonometric, exponential, geometric, matrix "
                "and vector-relational functions, modf, texture, textureLod, textureGrad, "
                "texelFetch, textureSize (and texture2D)")


@dataclass(frozen=True, slots=True)
class Param:
    name: str
    type: FType
    qual: str  # "in", "out" or "inout"
    const: bool


@dataclass(frozen=True, slots=True)
class FuncDef:
    name: str
    params: tuple[Param, ...]
    ret: FType | None  # None: void
    body: TSNode
    node: TSNode  # the function_definition

    @property
    def name_node(self) -> TSNode:
        decl = next(c for c in self.node.children if c.type == "function_declarator")
        return decl.child_by_field_name("name") or decl

    @property
    def signature(self) -> str:
        args = ", ".join(f"{'' if p.qual == 'in' else p.qual + ' '}{p.type}" for p in self.params)
        return f"{self.ret or 'void'} {self.name}({args})"


class CallLowerer(AssignLowerer):
    functions: dict[str, list[FuncDef]]
    prototypes: set[str]

    def inline(self, fn: FuncDef, args: list[Value | None],
               node: TSNode) -> tuple[Value | None, list[Value]]:
        """Run `fn` on `args` (None for `out` parameters); its result and final parameter values."""
        raise NotImplementedError

    def call(self, node: TSNode) -> Value | None:
        fn_node = node.child_by_field_name("function")
        args_node = node.child_by_field_name("arguments")
        arg_nodes = named_children(args_node) if args_node is not None else []
        assert fn_node is not None
        if fn_node.type == "field_expression":
            return self._method(fn_node, arg_nodes, node)
        if fn_node.type == "subscript_expression":  # `S[2](a, b)`: an array of structs
            base = fn_node.child_by_field_name("argument")
            size = fn_node.child_by_field_name("index")
            if base is not None and size is not None and text(base) in self.structs:
                args = [self.expr(a) for a in arg_nodes]
                array_t = ArrayT(self.structs[text(base)], self.const_int(size))
                return self.construct_value(array_t, args, arg_nodes, node)
            raise self.error(fn_node, "this expression cannot be called",
                             "call a function or a constructor")
        if fn_node.type == "type_specifier" and text(fn_node) in RENAMED:
            # `texture2D` is also a Vulkan GLSL type name; here it is GLSL 100's texture()
            return self._builtin(RENAMED[text(fn_node)], text(fn_node), fn_node, arg_nodes)
        if fn_node.type == "type_specifier":
            args = [self.expr(a) for a in arg_nodes]
            sizes = [len(args)]
            first = fn_node.children[0]
            arrays = [c for c in fn_node.children if c.type == "array_specifier"]
            if first.type == "type_identifier" and text(first) in self.structs:
                t: FType = self.with_arrays(self.structs[text(first)], arrays, sizes)
            else:
                t = self.with_arrays(self.base_type_no_arrays(fn_node), arrays, sizes)
            return self.construct_value(t, args, arg_nodes, node)
        name = text(fn_node)
        if name in self.structs and name not in self.functions:
            args = [self.expr(a) for a in arg_nodes]
            return self.construct_value(self.structs[name], args, arg_nodes, node)
        if name in self.functions:
            return self._user_call(name, fn_node, arg_nodes, node)
        if name == "modf":
            return self._modf(arg_nodes, node)
        builtin = RENAMED.get(name, name)
        if is_builtin(builtin):
            return self._builtin(builtin, name, fn_node, arg_nodes)
        if name in self.prototypes:
            raise self.error(fn_node, f"function '{name}' is declared but never defined",
                             f"add a body for '{name}' (a prototype alone cannot be inlined)")
        if name in UNSUPPORTED_BUILTINS:
            raise self.error(fn_node, f"built-in function '{name}' is not supported", BUILTIN_HINT)
        raise self.error(fn_node, f"unknown function '{name}'",
                         "call a function defined above, a constructor, or a GLSL built-in")

    def base_type_no_arrays(self, spec: TSNode) -> FType:
        first = spec.children[0]
        if first.type in ("struct_specifier", "type_identifier"):
            return self.base_type(spec)
        from bandlimit.ir import parse_type_name

        t = parse_type_name(text(first))
        if t is None or t.scalar in ("void", "sampler2D"):
            raise self.error(first, f"'{text(first)}' has no constructor", BUILTIN_HINT)
        return t

    def _method(self, fn_node: TSNode, arg_nodes: list[TSNode], node: TSNode) -> Value:
        arg, field = fn_node.child_by_field_name("argument"), fn_node.child_by_field_name("field")
        assert arg is not None and field is not None
        if text(field) != "length" or arg_nodes:
            raise self.error(field, f"unknown method '{text(field)}'",
                             "only .length() is supported")
        t = type_of(self.expr(arg))
        if isinstance(t, ArrayT):
            return const(t.length, INT)
        if isinstance(t, Type) and (t.is_vector or t.is_matrix or t.is_array):
            return const(t.length or (t.cols if t.is_matrix else t.n), INT)
        raise self.error(fn_node, f"a {t} has no length()",
                         "arrays, vectors and matrices have .length()")

    def _builtin(self, name: str, spelled: str, fn_node: TSNode, arg_nodes: list[TSNode]) -> Node:
        args = [self.plain(a) for a in arg_nodes]
        types = tuple(a.type for a in args)
        if resolve_builtin(name, types) is None and any(t.scalar == "float" for t in types):
            # GLSL 330's implicit int -> float conversion, e.g. pow(x, 2)
            # converting a Node to a basic type gives a Node
            args = [cast(Node, self.convert(a, a.type.with_scalar("float"), an))
                    if a.type.scalar in ("int", "uint")
                    and name not in ("texelFetch", "textureSize")
                    else a for a, an in zip(args, arg_nodes)]
            types = tuple(a.type for a in args)
        if resolve_builtin(name, types) is None:
            sig = ", ".join(str(t) for t in types)
            raise self.error(fn_node, f"no overload of built-in {spelled}({sig})", BUILTIN_HINT)
        return call(name, args)

    def _modf(self, arg_nodes: list[TSNode], node: TSNode) -> Node:
        if len(arg_nodes) != 2:
            raise self.error(node, "modf takes 2 arguments",
                             "modf(x, out whole) returns the fraction")
        x = self.plain(arg_nodes[0])
        lv = self.lvalue(arg_nodes[1])
        whole = call("trunc", [x])
        self.write(lv, whole, arg_nodes[1])
        return sub(x, whole)

    def _user_call(self, name: str, fn_node: TSNode, arg_nodes: list[TSNode],
                   node: TSNode) -> Value | None:
        args = [self.expr(a) for a in arg_nodes]
        fn = self._resolve(name, [type_of(a) for a in args], fn_node)
        inputs: list[Value | None] = []
        lvalues: list[LValue | None] = []
        for p, a, an in zip(fn.params, args, arg_nodes):
            lvalues.append(self.lvalue(an) if p.qual != "in" else None)
            inputs.append(None if p.qual == "out"
                          else self.convert(a, p.type, an, f"argument '{p.name}'"))
        result, finals = self.inline(fn, inputs, node)
        if isinstance(result, Node):
            self.calls.setdefault(result, InlinedCall(
                name, tuple(a if isinstance(a, Node) else None for a in inputs)))
        for lv, an, final in zip(lvalues, arg_nodes, finals):
            if lv is not None:
                self.write(lv, final, an)
        return result

    def _resolve(self, name: str, types: list[FType], fn_node: TSNode) -> FuncDef:
        candidates = self.functions[name]
        exact = [f for f in candidates if [p.type for p in f.params] == types]
        if exact:
            return exact[0]
        for f in candidates:
            if len(f.params) == len(types) and all(
                    can_convert(t, p.type) if p.qual == "in"
                    else t == p.type or can_convert(t, p.type)
                    for p, t in zip(f.params, types)):
                return f
        sig = ", ".join(str(t) for t in types)
        have = "; ".join(f.signature for f in candidates)
        counts = {len(f.params) for f in candidates}
        if len(types) not in counts:
            n = " or ".join(str(c) for c in sorted(counts))
            raise self.error(fn_node, f"function '{name}' takes {n} argument(s), got {len(types)}",
                             f"defined: {have}")
        raise self.error(fn_node, f"no overload of '{name}' takes ({sig})", f"defined: {have}")
