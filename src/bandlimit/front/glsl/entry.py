"""Finding the entry point (DESIGN §1) from the syntax tree alone, before validation.

`shade(vec2 p)` or `shade(vec3 p)` (a solid texture) returning float/vec3/vec4, Shadertoy's
`void mainImage(out vec4, in vec2)`, or a plain `void main()` writing `gl_FragColor` or one
declared `out vec4`, reading `gl_FragCoord` or per-pixel `in`/`varying` inputs (the three.js
`ShaderMaterial` and WebGL2 forms). The search order is shade, mainImage, main; `entry=NAME`
picks another function with one of those signatures.
"""

from __future__ import annotations

from dataclasses import dataclass

from bandlimit.diagnostics import BandlimitError, Diagnostic, Span
from bandlimit.front.glsl.parse import TSNode, span_of
from bandlimit.front.glsl.preprocess import Preprocessed
from bandlimit.front.glsl.typenames import named_children, text
from bandlimit.ir import FLOAT, VEC2, VEC3, VEC4, Entry, Type, parse_type_name
from bandlimit.ir.program import Varying

DEFAULT_ENTRIES = ("shade", "mainImage", "main")
ENTRY_HINT = ("define `vec3 shade(vec2 p)` (float or vec4 results also work), Shadertoy's "
              "`void mainImage(out vec4 fragColor, in vec2 fragCoord)`, or a plain `void main()` "
              "writing gl_FragColor or an `out vec4`")


@dataclass(frozen=True, slots=True)
class Signature:
    """A function's signature as written (type names, qualifiers), no semantic analysis."""

    name: str
    ret: str
    params: tuple[tuple[str, str, str], ...]  # (qualifier, type name, parameter name)
    node: TSNode  # the function_definition
    name_node: TSNode


def _type_name(node: TSNode | None) -> str:
    if node is None:
        return ""
    spec = node if node.type == "type_specifier" else next(
        (c for c in node.children if c.type == "type_specifier"), None)
    if spec is None:
        return ""
    return "".join(text(c) for c in spec.children) if spec.children else text(spec)


def signatures(root: TSNode) -> list[Signature]:
    out = []
    for fn in root.children:
        if fn.type != "function_definition":
            continue
        decl = next((c for c in fn.children if c.type == "function_declarator"), None)
        if decl is None:
            continue
        name_node = decl.child_by_field_name("name")
        params_node = decl.child_by_field_name("parameters")
        params = []
        for p in named_children(params_node) if params_node is not None else []:
            if p.type != "parameter_declaration":
                continue
            quals = [text(q) for c in p.children if c.type == "type_qualifier" for q in c.children
                     if q.type == "storage_qualifier"]
            qual = next((q for q in quals if q in ("in", "out", "inout")), "in")
            pname = p.child_by_field_name("name")
            tname = _type_name(p.child_by_field_name("type"))
            if tname == "void" and pname is None:
                continue
            params.append((qual, tname, text(pname) if pname is not None else ""))
        assert name_node is not None
        out.append(Signature(text(name_node), _type_name(decl.child_by_field_name("return_type")),
                             tuple(params), fn, name_node))
    return out


def _kind(sig: Signature) -> str | None:
    ret = parse_type_name(sig.ret)
    if ret in (FLOAT, VEC3, VEC4) and len(sig.params) == 1 \
            and sig.params[0][:2] in (("in", "vec2"), ("in", "vec3")):
        return "shade"
    if sig.ret == "void" and len(sig.params) == 2 and sig.params[0][:2] == ("out", "vec4") \
            and sig.params[1][:2] == ("in", "vec2"):
        return "mainImage"
    if sig.ret == "void" and not sig.params:
        return "main"
    return None


def storage_declarations(root: TSNode, storage: tuple[str, ...]
                         ) -> list[tuple[str, str, TSNode, tuple[str, ...]]]:
    """Global variables with one of the `storage` qualifiers: (type name, name, declarator,
    every qualifier of its list as written)."""
    found = []
    for decl in root.children:
        if decl.type != "declaration":
            continue
        for dl in (c for c in decl.children if c.type == "declarator_list"):
            type_name = ""
            quals: tuple[str, ...] = ()
            for d in named_children(dl):
                type_node = next((c for c in d.children if c.type == "type"), None)
                if type_node is not None:
                    type_name = _type_name(type_node)
                    quals = tuple(text(q) for c in type_node.children
                                  if c.type == "type_qualifier" for q in c.children)
                name = d.child_by_field_name("name")
                if name is not None and any(q in storage for q in quals):
                    found.append((type_name, text(name), d, quals))
    return found


def output_declarations(root: TSNode) -> list[tuple[str, str, TSNode]]:
    """Global `out` variables: (type name, name, declarator)."""
    return [(t, n, d) for t, n, d, _ in storage_declarations(root, ("out",))]


VARYING_TYPES = frozenset({"float", "vec2", "vec3", "vec4", "int", "ivec2", "ivec3", "ivec4",
                           "uint", "uvec2", "uvec3", "uvec4"})
VARYING_HINT = ("per-pixel inputs may be float, vec2, vec3 or vec4 (flat int/uint vectors too); "
                "pass other values as uniforms")


def varying_declarations(pp: Preprocessed, root: TSNode) -> tuple[Varying, ...]:
    """The fragment shader's `in`/`varying` inputs, in declaration order."""
    out = []
    for tname, name, node, quals in storage_declarations(root, ("in", "varying")):
        t = parse_type_name(tname)
        array = any(c.type == "array_specifier" for c in node.children)
        if tname not in VARYING_TYPES or t is None or array:
            name_node = node.child_by_field_name("name") or node
            raise BandlimitError([Diagnostic(
                f"the input '{name}' is a {tname}{'[]' if array else ''}: not a type bandlimit "
                "can take per pixel", span_of(pp, name_node), VARYING_HINT)])
        interpolation = next((q for q in quals if q in ("flat", "smooth", "noperspective")), "")
        if t.scalar != "float" and interpolation != "flat":
            interpolation = "flat"  # GLSL requires it; glslang reports its absence
        keyword = "varying" if "varying" in quals else "in"
        out.append(Varying(name, t, keyword, interpolation))
    return tuple(out)


def find_entry(pp: Preprocessed, root: TSNode, entry: str | None = None) -> tuple[Entry, Signature]:
    sigs = signatures(root)
    names = (entry,) if entry else DEFAULT_ENTRIES
    for name in names:
        candidates = [s for s in sigs if s.name == name]
        if not candidates:
            continue
        good = [(s, k) for s in candidates if (k := _kind(s)) is not None]
        if not good:
            s = candidates[0]
            shown = f"{s.ret} {s.name}({', '.join(' '.join(p) for p in s.params)})"
            raise BandlimitError([Diagnostic(f"entry point '{name}' has an unsupported signature: "
                                             f"{shown}", span_of(pp, s.name_node), ENTRY_HINT)])
        sig, kind = good[0]
        return _entry(pp, root, sig, kind), sig
    if entry:
        at = sigs[0].name_node if sigs else None
        defined = f"; defined functions: {', '.join(s.name for s in sigs)}" if sigs else ""
        raise BandlimitError([Diagnostic(f"no function named '{entry}' (the requested entry point)",
                                         _span_or_start(pp, at), ENTRY_HINT + defined)])
    at = sigs[-1].name_node if sigs else None
    raise BandlimitError([Diagnostic("no entry point: expected a function named shade, "
                                     "mainImage or main",
                                     _span_or_start(pp, at), ENTRY_HINT + (
                                         "; or pick one of the functions "
                                         "with --entry NAME" if sigs else ""))])


def _span_or_start(pp: Preprocessed, node: TSNode | None) -> Span:
    if node is not None:
        return span_of(pp, node)
    for i, line in enumerate(pp.source.text.split("\n")):
        if line.strip():
            col = len(line) - len(line.lstrip()) + 1
            return Span(pp.source, i + 1, col, i + 1, col + 1)
    return Span(pp.source, 1, 1, 1, 2)


def _entry(pp: Preprocessed, root: TSNode, sig: Signature, kind: str) -> Entry:
    if kind == "shade":
        ret = parse_type_name(sig.ret)
        assert ret is not None
        if sig.params[0][1] == "vec3":  # a solid texture: its point is its one input
            return Entry("shade", sig.name, sig.params[0][2], ret,
                         varyings=(Varying(sig.params[0][2], VEC3, "param"),))
        return Entry("shade", sig.name, sig.params[0][2], ret)
    if kind == "mainImage":
        return Entry("mainImage", sig.name, sig.params[1][2], VEC4, out_name=sig.params[0][2])
    outs = output_declarations(root)
    if len(outs) > 1:
        raise BandlimitError([Diagnostic("more than one output variable is not supported",
                                         span_of(pp, outs[1][2]),
                                         "declare one `out vec4` colour output")])
    if outs and outs[0][0] != "vec4":
        tname, name, node = outs[0]
        raise BandlimitError([Diagnostic(f"the output '{name}' must be a vec4, not {tname}",
                                         span_of(pp, node),
                                         "declare it as `out vec4 " + name + ";`")])
    out_name = outs[0][1] if outs else "gl_FragColor"
    return Entry("main", sig.name, "gl_FragCoord", VEC4, out_name=out_name,
                 varyings=varying_declarations(pp, root))


def input_type(entry: Entry) -> Type:
    """The type of the entry's spatial input before the lowering picks a varying."""
    if entry.kind == "shade" and entry.varyings:
        return entry.varyings[0].type
    return VEC4 if entry.kind == "main" else VEC2
