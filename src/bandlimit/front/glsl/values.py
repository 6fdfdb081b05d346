"""Front-end values: IR nodes, plus the structs and arrays that the IR does not have.

A struct is a record of field values and a local array a tuple of element values, so field
writes and constant-index writes are cheap functional updates; both become IR nodes only where
needed (a computed index reads `index(construct(T[n], elems), i)`). `select_value` merges two
values of one type element by element, sharing what did not change.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

from bandlimit.ir import BOOL, Node, Type, bconst, const, construct, index, select, unary
from bandlimit.ir.build import binary
from bandlimit.ir.ops import Op

_RANK = {"bool": 0, "int": 1, "uint": 2, "float": 3}


@dataclass(frozen=True, slots=True)
class StructT:
    name: str
    fields: tuple[tuple[str, FType], ...]

    def field_index(self, name: str) -> int | None:
        for i, (fname, _) in enumerate(self.fields):
            if fname == name:
                return i
        return None

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, slots=True)
class ArrayT:
    elem: FType
    length: int

    def __str__(self) -> str:
        return f"{self.elem}[{self.length}]"


FType = Type | StructT | ArrayT


@dataclass(frozen=True, slots=True)
class StructVal:
    type: StructT
    fields: tuple[Value, ...]

    def field(self, i: int) -> Value:
        return self.fields[i]

    def with_field(self, i: int, value: Value) -> StructVal:
        return StructVal(self.type, self.fields[:i] + (value,) + self.fields[i + 1:])


@dataclass(frozen=True, slots=True)
class ArrayVal:
    type: ArrayT
    elems: tuple[Value, ...]

    def with_elem(self, i: int, value: Value) -> ArrayVal:
        return ArrayVal(self.type, self.elems[:i] + (value,) + self.elems[i + 1:])


Value = Node | StructVal | ArrayVal


def type_of(value: Value) -> FType:
    return value.type


def ir_type(t: FType) -> Type | None:
    """The IR type of a front-end type (an array of a plain type is an IR array), or None."""
    if isinstance(t, Type):
        return t
    if isinstance(t, ArrayT) and isinstance(t.elem, Type):
        return t.elem.array_of(t.length)
    return None


def zero(t: FType) -> Value:
    """The value of an unwritten variable (GLSL leaves it undefined; zero is as good)."""
    if isinstance(t, StructT):
        return StructVal(t, tuple(zero(ft) for _, ft in t.fields))
    if isinstance(t, ArrayT):
        return ArrayVal(t, tuple(zero(t.elem) for _ in range(t.length)))
    return const(False if t.scalar == "bool" else 0, t)


def as_node(value: Value) -> Node:
    """An IR node for a plain value or an array of plain values."""
    if isinstance(value, Node):
        return value
    if isinstance(value, ArrayVal):
        ty = ir_type(value.type)
        if ty is not None:
            return construct(ty, [as_node(e) for e in value.elems])
    raise TypeError(f"{type_of(value)} has no single IR node")


def select_value(cond: Node, a: Value, b: Value) -> Value:
    """`cond ? a : b` for values of one type, sharing unchanged parts."""
    if a is b:
        return a
    if isinstance(a, StructVal) and isinstance(b, StructVal):
        return StructVal(a.type,
                         tuple(select_value(cond, x, y) for x, y in zip(a.fields, b.fields)))
    if isinstance(a, ArrayVal) and isinstance(b, ArrayVal):
        return ArrayVal(a.type, tuple(select_value(cond, x, y) for x, y in zip(a.elems, b.elems)))
    assert isinstance(a, Node) and isinstance(b, Node)
    if a.type == BOOL and a.op == Op.CONST and b.op == Op.CONST:
        # select(c, true, false) is c itself: keeps merged flags small
        if a.attr[0] and not b.attr[0]:
            return cond
        if b.attr[0] and not a.attr[0]:
            return unary("not", cond)
    if a.type == BOOL and (b.op == Op.CONST and not b.attr[0]):
        return binary("and", cond, a)  # c ? a : false
    if a.type == BOOL and (a.op == Op.CONST and a.attr[0]):
        return binary("or", cond, b)  # c ? true : b
    return select(cond, a, b)


def index_value(value: Value, i: Node) -> Value:
    """`value[i]` for a computed index `i` of an array (any element type), matrix or vector."""
    if isinstance(value, ArrayVal):
        if i.op == Op.CONST:
            return value.elems[int(i.attr[0])]
        return gather(value, i)
    assert isinstance(value, Node), "a struct is not indexable (the lowering checks first)"
    return index(value, i)


def gather(arr: ArrayVal, i: Node) -> Value:
    elem_t = arr.type.elem
    if isinstance(elem_t, StructT):
        rows = [cast(StructVal, e) for e in arr.elems]  # an array of structs holds StructVals
        return StructVal(elem_t, tuple(
            gather(ArrayVal(ArrayT(ft, arr.type.length), tuple(e.fields[k] for e in rows)), i)
            for k, (_, ft) in enumerate(elem_t.fields)))
    if isinstance(elem_t, ArrayT):
        raise TypeError("arrays of arrays are not supported")
    return index(as_node(arr), i)


def equal_values(a: Value, b: Value) -> Node:
    """`a == b` for any values of one type (structs and arrays compare every part)."""
    if isinstance(a, Node) and isinstance(b, Node):
        return binary("eq", a, b)
    parts_a = a.fields if isinstance(a, StructVal) else a.elems  # type: ignore[union-attr]
    parts_b = b.fields if isinstance(b, StructVal) else b.elems  # type: ignore[union-attr]
    out: Node = bconst(True)
    for x, y in zip(parts_a, parts_b):
        e = equal_values(x, y)
        out = e if out.op == Op.CONST and out.attr[0] else binary("and", out, e)
    return out


def common_scalar(a: Type, b: Type) -> str:
    """The scalar both operands of a binary operator convert to (int < uint < float)."""
    return a.scalar if _RANK.get(a.scalar, 0) >= _RANK.get(b.scalar, 0) else b.scalar


def converted(node: Node, scalar: str) -> Node:
    """`node` converted to `scalar` components (an explicit `construct`)."""
    if node.type.scalar == scalar:
        return node
    return construct(node.type.with_scalar(scalar), [node])  # type: ignore[arg-type]


def can_convert(src: FType, dst: FType) -> bool:
    """GLSL's implicit conversions: int -> uint -> float, component-wise, same shape."""
    if src == dst:
        return True
    if not (isinstance(src, Type) and isinstance(dst, Type)):
        return False
    if (src.n, src.cols, src.length) != (dst.n, dst.cols, dst.length):
        return False
    return (src.scalar, dst.scalar) in (("int", "uint"), ("int", "float"), ("uint", "float"))
