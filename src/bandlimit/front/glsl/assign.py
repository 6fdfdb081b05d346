"""Assignments in the expression lowering: lvalues as paths of field/index/swizzle steps,
reads through a path, and writes that rebuild the whole variable (locals are SSA values, so
`a.b[1] = x` replaces `a` by a copy with one part changed), plus `=`, `op=`, `++` and `--`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

from bandlimit.front.glsl.lower_expr import EXPR_HINT, ExprLowerer, Step
from bandlimit.front.glsl.parse import TSNode
from bandlimit.front.glsl.typenames import named_children, text
from bandlimit.front.glsl.values import ArrayVal, StructVal, Value, index_value, type_of, zero
from bandlimit.ir import INT, Node, Type, component, const, construct, index, swizzle
from bandlimit.ir.ops import Op


@dataclass(frozen=True, slots=True)
class LValue:
    name: str
    steps: tuple[Step, ...]
    node: TSNode


class AssignLowerer(ExprLowerer):
    """The expression lowerer with assignments (the statement lowerer builds on it)."""

    def lvalue(self, node: TSNode) -> LValue:
        if node.type == "identifier":
            name = text(node)
            var = self.read_var(name, node)
            if var.kind != "var":
                what = {"const": "a const variable", "uniform": "a uniform",
                        "input": "a shader input",
                        "readonly": "a const parameter"}[var.kind]
                raise self.error(node, f"cannot assign to '{name}': it is {what}",
                                 "assign to a local copy instead, e.g. float t = x; t += 1.0;")
            return LValue(name, (), node)
        if node.type == "parenthesized_expression":
            return self.lvalue(named_children(node)[-1])
        if node.type == "field_expression":
            arg, field = node.child_by_field_name("argument"), node.child_by_field_name("field")
            assert arg is not None and field is not None
            base = self.lvalue(arg)
            _, step = self.field_of(self.read(base), text(field), field)
            picked = cast(tuple[int, ...], step[1])  # a swizzle step carries its components
            if step[0] == "swizzle" and len(set(picked)) != len(picked):
                raise self.error(field,
                                 f"cannot assign to swizzle .{text(field)} with "
                                 "repeated components",
                                 "each component may appear once on the left of '='")
            return LValue(base.name, base.steps + (step,), node)
        if node.type == "subscript_expression":
            arg, idx = node.child_by_field_name("argument"), node.child_by_field_name("index")
            assert arg is not None and idx is not None
            base = self.lvalue(arg)
            i = self.plain(idx)
            self.element(self.read(base), i, idx)
            if i.op != Op.CONST:
                raise self.error(idx, "assignment at a computed index is not supported",
                                 "array and vector writes need an index that is constant after "
                                 "loop unrolling (e.g. a loop counter); reads may use any index")
            return LValue(base.name, base.steps + (("index", int(i.attr[0])),), node)
        raise self.error(node, "this expression cannot be assigned to",
                         "assign to a variable, a field, a swizzle or an element")

    def read(self, lv: LValue) -> Value:
        var = self.read_var(lv.name, lv.node)
        value = zero(var.type) if var.value is None else var.value
        for kind, arg in lv.steps:
            value = self._step(value, kind, arg)
        return value

    @staticmethod
    def _step(value: Value, kind: str, arg: object) -> Value:
        if kind == "field":
            assert isinstance(value, StructVal) and isinstance(arg, int)
            return value.fields[arg]
        if kind == "index":
            assert isinstance(arg, int)
            return index_value(value, const(arg, INT))
        assert isinstance(value, Node) and isinstance(arg, tuple)
        return value if value.type.is_scalar else swizzle(value, arg)

    def _update(self, base: Value, steps: tuple[Step, ...], new: Value) -> Value:
        if not steps:
            return new
        (kind, arg), rest = steps[0], steps[1:]
        if kind == "field":
            assert isinstance(base, StructVal) and isinstance(arg, int)
            return base.with_field(arg, self._update(base.fields[arg], rest, new))
        if kind == "index":
            assert isinstance(arg, int)
            if isinstance(base, ArrayVal):
                return base.with_elem(arg, self._update(base.elems[arg], rest, new))
            assert isinstance(base, Node)
            if base.type.is_vector:
                return self._update(base, (("swizzle", (arg,)),) + rest, new)
            cols = [index(base, const(k, INT)) for k in range(base.type.cols)]
            col = self._update(cols[arg], rest, new)
            assert isinstance(col, Node)  # a matrix column is a vector
            cols[arg] = col
            return construct(base.type, cols)
        assert isinstance(base, Node) and isinstance(arg, tuple)
        if base.type.is_scalar:
            return self._update(base, rest, new)
        part = self._update(swizzle(base, arg), rest, new)
        assert isinstance(part, Node)
        comps = [component(base, k) for k in range(base.type.n)]
        for j, k in enumerate(arg):
            comps[k] = component(part, j)
        return construct(base.type, comps)

    def write(self, lv: LValue, value: Value, node: TSNode) -> Value:
        """Store `value` (converted to the target's type) at `lv`; returns the stored value."""
        target = self.read(lv)
        value = self.convert(value, type_of(target), node, "assignment")
        var = self.read_var(lv.name, lv.node)
        whole = zero(var.type) if var.value is None else var.value
        self.assign(lv.name, self._update(whole, lv.steps, value))
        return value

    def _x_assignment_expression(self, node: TSNode) -> Value:
        left, right, op = (node.child_by_field_name(f) for f in ("left", "right", "operator"))
        assert left is not None and right is not None and op is not None
        lv = self.lvalue(left)
        value = self.expr(right)
        op_text = text(op)
        if op_text != "=":
            value = self.binary_op(op_text[:-1], self.read(lv), value, op)
        return self.write(lv, value, node)

    def _x_update_expression(self, node: TSNode) -> Value:
        arg, op = node.child_by_field_name("argument"), node.child_by_field_name("operator")
        assert arg is not None and op is not None
        lv = self.lvalue(arg)
        old = self.read(lv)
        if not (isinstance(old, Node) and old.type.is_numeric):
            raise self.error(node, f"'{text(op)}' needs a number, got {type_of(old)}", EXPR_HINT)
        one = const(1, Type(old.type.scalar))
        new = self.binary_op("+" if text(op) == "++" else "-", old, one, op)
        self.write(lv, new, node)
        prefix = node.children[0].type in ("++", "--")
        return new if prefix else old
