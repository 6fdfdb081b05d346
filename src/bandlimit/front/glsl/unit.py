"""Lowering a whole translation unit: global declarations in order (structs, uniforms,
consts, initialised globals, per-pixel `in`/`varying` inputs, function definitions), then the
entry point inlined into one `Program`.

A plain fragment shader with inputs is band-limited over one of them, its *spatial input*:
of the inputs the result reads, a surface coordinate (vec2) first, then a position, then any
other smooth one (`inputs.role_of`); the others it reads are *held* (constant under the pixel
kernel, passed by value; docs/frontend.md, "Per-pixel inputs")."""

from __future__ import annotations

from dataclasses import replace

from bandlimit.front.glsl.calls import FuncDef, Param
from bandlimit.front.glsl.entry import input_type
from bandlimit.front.glsl.lower_stmt import UNIFORM_HINT, Declarator, StmtLowerer
from bandlimit.front.glsl.parse import TSNode
from bandlimit.front.glsl.preprocess import Preprocessed
from bandlimit.front.glsl.scope import Frame, Scope, Var
from bandlimit.front.glsl.typenames import named_children, text
from bandlimit.front.glsl.values import ArrayT, FType, StructT, as_node
from bandlimit.inputs import THREE_FRAGMENT_UNIFORMS, role_of
from bandlimit.ir import VEC4, Entry, Node, Program, Type, Uniform, input_, parse_type_name, uniform
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.ir.program import Varying
from bandlimit.shadertoy import INPUTS

# Shadertoy's inputs as IR types, from the one table the renderer also reads; the lowering has
# no uniform arrays, so `iChannelResolution[4]` stays undeclared (an unknown identifier).
SHADERTOY_UNIFORMS: dict[str, Type] = {
    name: t for name, i in INPUTS.items()
    if not i.array and (t := parse_type_name(i.glsl_type)) is not None}
# What three.js declares before a ShaderMaterial fragment shader (the shader uses them undeclared).
THREE_UNIFORMS: dict[str, Type] = {
    name: t for name, glsl in THREE_FRAGMENT_UNIFORMS.items()
    if (t := parse_type_name(glsl)) is not None}
IMPLICIT_UNIFORMS: dict[str, Type] = {**SHADERTOY_UNIFORMS, **THREE_UNIFORMS}
STORAGE = ("uniform", "in", "out", "varying", "attribute", "buffer", "shared", "inout")


class ShaderLowerer(StmtLowerer):
    def __init__(self, pp: Preprocessed, root: TSNode, entry: Entry) -> None:
        super().__init__(pp)
        self.root = root
        self.entry = entry
        self.functions: dict[str, list[FuncDef]] = {}
        self.function_order: list[str] = []
        self.prototypes: set[str] = set()
        self.globals: Scope = {}
        self.frame = Frame("<global>", [self.globals])
        self.uniforms: list[Uniform] = []
        self.implicit: set[str] = set()
        if entry.kind == "main" and not entry.varyings:
            self.globals["gl_FragCoord"] = Var("gl_FragCoord", VEC4, input_("gl_FragCoord", VEC4),
                                               "input")

    # -- variables ----------------------------------------------------------------------

    def read_var(self, name: str, node: TSNode) -> Var:
        found = self.frame.lookup(name)
        if found is not None:
            return found[1]
        if name in IMPLICIT_UNIFORMS:
            t = IMPLICIT_UNIFORMS[name]
            self.implicit.add(name)
            var = Var(name, t, uniform(name, t), "uniform")
            self.globals[name] = var
            return var
        if name == "gl_FragCoord" and self.entry.varyings:
            raise self.error(node, "gl_FragCoord together with in/varying inputs is not supported",
                             "read the surface coordinate from a varying instead")
        if name == "gl_FragCoord":
            raise self.error(node, "gl_FragCoord is only supported in a plain main() shader",
                             f"use the entry point's coordinate parameter '{self.entry.param}'")
        if name == "gl_FragColor":
            raise self.error(node, "gl_FragColor is only written by a plain main() shader",
                             "return the colour from the entry point instead")
        if name.startswith("gl_"):
            raise self.error(node, f"built-in variable '{name}' is not supported",
                             "shaders may read gl_FragCoord (in main()) and write gl_FragColor")
        if name in self.functions:
            raise self.error(node, f"'{name}' is a function, not a variable", "call it: name(...)")
        raise self.error(node, f"unknown identifier '{name}'", "declare variables before use")

    # -- declarations -------------------------------------------------------------------

    def declare_globals(self) -> None:
        for item in self.root.children:
            if item.type == "function_definition":
                self._function(item)
            elif item.type == "declaration":
                self._global_declaration(item)
        if self.entry.kind == "main" and self.entry.out_name == "gl_FragColor":
            self.globals["gl_FragColor"] = Var("gl_FragColor", VEC4, None)

    def _function(self, node: TSNode) -> None:
        decl = next(c for c in node.children if c.type == "function_declarator")
        name_node = decl.child_by_field_name("name")
        assert name_node is not None
        name = text(name_node)
        ret_node = decl.child_by_field_name("return_type")
        ret: FType | None = None
        if ret_node is not None and _is_void(ret_node):
            ret = None
        elif ret_node is not None:
            ret = self.type_of_type_node(ret_node)
        params: list[Param] = []
        params_node = decl.child_by_field_name("parameters")
        for p in named_children(params_node) if params_node is not None else []:
            if p.type != "parameter_declaration":
                continue
            type_node = p.child_by_field_name("type")
            pname = p.child_by_field_name("name")
            if type_node is not None and text(type_node) == "void" and pname is None:
                continue
            assert type_node is not None
            quals = self.qualifiers(p)
            t = self.with_arrays(self.base_type(type_node),
                                 [c for c in p.children if c.type == "array_specifier"])
            qual = next((q for q in quals if q in ("in", "out", "inout")), "in")
            params.append(Param(text(pname) if pname is not None else f"_arg{len(params)}", t, qual,
                                "const" in quals))
        body = node.child_by_field_name("body") or next(
            c for c in node.children if c.type == "compound_statement")
        fn = FuncDef(name, tuple(params), ret, body, node)
        overloads = self.functions.setdefault(name, [])
        if any([p.type for p in f.params] == [p.type for p in params] for f in overloads):
            raise self.error(name_node, f"function '{name}' is defined twice with one signature",
                             "give the second definition another name or other parameter types")
        overloads.append(fn)
        if name not in self.function_order:
            self.function_order.append(name)

    def _global_declaration(self, node: TSNode) -> None:
        if any(c.type == "field_declaration_list" for c in node.children):
            raise self.error(node, "interface blocks (uniform or buffer blocks) are not supported",
                             UNIFORM_HINT)
        dl = next((c for c in node.children if c.type == "declarator_list"), None)
        if dl is None:  # a precision statement or a function prototype
            proto = next((c for c in node.children if c.type == "function_declarator"), None)
            name = proto.child_by_field_name("name") if proto is not None else None
            if name is not None:
                self.prototypes.add(text(name))
            return
        for d in self.declarators(dl):
            self._global_variable(d)

    def _global_variable(self, d: Declarator) -> None:
        storage = [q for q in d.quals if q in STORAGE]
        if storage and storage[0] in ("uniform", "out"):
            t = self.with_arrays(d.base, list(d.specs))
            self.check_undeclared(d.name, d.name_node)
            if storage[0] == "uniform":
                self._uniform(d.name, t, d.name_node)
            else:
                self.globals[d.name] = Var(d.name, t, None)
            return
        if storage and storage[0] in ("in", "varying") and self.entry.kind == "main":
            self.check_undeclared(d.name, d.name_node)
            v = next(v for v in self.entry.varyings if v.name == d.name)  # typed by `entry`
            node = input_(v.name, v.type)
            self.globals[d.name] = Var(d.name, v.type, node, "input")
            self.spans.setdefault(node, self.span(d.name_node))  # where its diagnostics point
            return
        if storage:
            raise self.error(d.where, f"'{storage[0]}' variables are not supported",
                             "per-pixel inputs are the entry's coordinate or, in a plain main(), "
                             "gl_FragCoord or in/varying globals; use uniforms for parameters")
        self.reject_qualifiers(d, "global", "globals may be const, uniform or out")
        t, value = self.variable(d)
        self.declare(d.name, t, value, "const" if "const" in d.quals else "var", d.name_node)

    def _uniform(self, name: str, t: FType, node: TSNode) -> None:
        if isinstance(t, (ArrayT, StructT)):
            kind = "arrays" if isinstance(t, ArrayT) else "structs"
            raise self.error(node, f"uniform {kind} are not supported ('{name}' is a {t})",
                             UNIFORM_HINT)
        self.globals[name] = Var(name, t, uniform(name, t), "uniform")
        self.uniforms.append(Uniform(name, t, True))

    # -- the program --------------------------------------------------------------------

    def lower(self, version: str | None, dialect: str) -> Program:
        self.declare_globals()
        e = self.entry
        fns = [f for f in self.functions[e.name] if _matches(f, e)]
        assert fns, e
        fn = fns[0]
        inp = input_(e.param, input_type(e))
        if e.kind == "shade":
            result, _ = self.inline(fn, [inp], fn.node)
        elif e.kind == "mainImage":
            _, finals = self.inline(fn, [None, inp], fn.node)
            result = finals[0]
        else:
            self.inline(fn, [], fn.node)
            assert e.out_name is not None
            out = self.globals[e.out_name]
            if out.value is None:
                raise self.error(fn.name_node,
                                 f"main() never writes its output {e.out_name}",
                                 f"assign the pixel colour: {e.out_name} = vec4(...);")
            result = out.value
        assert result is not None
        node = as_node(result)
        uniforms = self.uniforms + [Uniform(n, t, False) for n, t in IMPLICIT_UNIFORMS.items()
                                    if n in self.implicit]
        held: tuple[Node, ...] = ()
        if e.kind == "main" and e.varyings:
            if all(v.type.scalar != "float" for v in e.varyings):
                raise self.error(fn.name_node, "every in/varying input is an integer: there is "
                                 "no per-pixel coordinate to band-limit over",
                                 "declare the surface coordinate as a float varying (vec2 vUv)")
            inp, held = spatial_varying(node, e.varyings)
            e = replace(e, param=inp.attr)
        return Program(
            entry=e, input=inp, result=node, uniforms=tuple(uniforms), held=held,
            functions=tuple(self.function_order), version=version,
            dialect="es300" if dialect == "es300" else "glsl330",
            spans=self.spans, names=self.names, calls=self.calls,
            output_decl=e.out_name if e.kind == "main" and e.out_name != "gl_FragColor" else None)


def _rank(v: Varying) -> int:
    """Which read input a program is band-limited over: lower first."""
    if v.interpolation == "flat" or v.type.scalar != "float":
        return 4  # constant over a primitive: no footprint
    return {"uv": 0, "position": 1, None: 2, "normal": 3}[role_of(v.name, v.type.glsl)]


def spatial_varying(result: Node, varyings: tuple[Varying, ...]) -> tuple[Node, tuple[Node, ...]]:
    """The spatial input among the varyings `result` reads (module docstring), and the other
    read ones (held), in declaration order; the first declared when it reads none."""
    nodes = {v.name: input_(v.name, v.type) for v in varyings}
    read = {n.attr for n in topological(result) if n.op == Op.INPUT}
    used = [v for v in varyings if v.name in read]
    smooth = [v for v in varyings if v.type.scalar == "float"]  # int inputs have no derivative
    assert smooth, "the lowerer rejects a shader whose inputs are all integers"
    best = min([v for v in used if v in smooth] or smooth, key=_rank)
    return nodes[best.name], tuple(nodes[v.name] for v in used if v is not best)


def _is_void(type_node: TSNode) -> bool:
    spec = next((c for c in type_node.children if c.type == "type_specifier"), None)
    return spec is not None and text(spec) == "void"


def _matches(fn: FuncDef, e: Entry) -> bool:
    types = [p.type for p in fn.params]
    if e.kind == "shade":
        return types == [input_type(e)] and fn.ret == e.result_type
    if e.kind == "mainImage":
        return types == [VEC4, Type("float", 2)] and fn.ret is None
    return not types and fn.ret is None

