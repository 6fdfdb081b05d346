"""Lowering GLSL expressions to IR values: literals, variables, operators, swizzles,
indexing and constructors (assignments, built on this, are in `assign.py`).

Every operator goes through the typed IR builders; the GLSL implicit conversions
(int -> uint -> float) are made explicit `construct` nodes first, so the IR stays valid GLSL ES.
"""

from __future__ import annotations

import re
from collections.abc import Container

from bandlimit.front.glsl.parse import TSNode
from bandlimit.front.glsl.scope import Frame, Var, is_false, is_true, land, lnot, lor
from bandlimit.front.glsl.typenames import MAX_NESTING, LowerContext, named_children, text
from bandlimit.front.glsl.values import (
    ArrayT,
    ArrayVal,
    FType,
    StructT,
    StructVal,
    Value,
    can_convert,
    common_scalar,
    converted,
    equal_values,
    index_value,
    select_value,
    type_of,
    zero,
)
from bandlimit.ir import (
    BOOL,
    INT,
    IRTypeError,
    Node,
    Type,
    const,
    construct,
    swizzle,
)
from bandlimit.ir.build import binary, unary
from bandlimit.ir.ops import Op

BINARY = {
    "+": "add", "-": "sub", "*": "mul", "/": "div", "%": "rem",
    "<": "lt", "<=": "le", ">": "gt", ">=": "ge", "==": "eq", "!=": "ne",
    "^^": "xor", "&": "bitand", "|": "bitor", "^": "bitxor", "<<": "shl", ">>": "shr",
}
_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
_FLOAT_LIT = re.compile(r"^(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?$")
EXPR_HINT = ("expressions may use literals, variables, swizzles, indexing, constructors, the "
             "GLSL operators and built-ins, and user functions")

_LITERALS: dict[str, Node] = {}  # literal text -> constant (a pure function of the text)

Step = tuple[str, object]  # ("field", i) | ("index", k) | ("swizzle", (i, ...))

def swizzle_indices(name: str, n: int) -> tuple[int, ...] | None:
    for letters in _SWIZZLE_SETS:
        if all(ch in letters for ch in name):
            idx = tuple(letters.index(ch) for ch in name)
            if 1 <= len(idx) <= 4 and all(i < n for i in idx):
                return idx
            return None
    return None


def has_effects(node: TSNode, functions: Container[str]) -> bool:
    """Whether an expression may assign (so a `?:` must merge its branches' variables):
    assignments, `++`/`--`, and calls of user functions (which may write globals).
    Iterative: a long `a + b + ...` is a parse tree as deep as it is long."""
    stack = [node]
    while stack:
        n = stack.pop()
        if n.type in ("assignment_expression", "update_expression"):
            return True
        if n.type == "function_call":
            fn = n.child_by_field_name("function")
            if fn is not None and text(fn) in functions:
                return True
        stack.extend(n.children)
    return False


class ExprLowerer(LowerContext):
    frame: Frame
    functions: Container[str]

    # -- hooks the statement lowerer provides -------------------------------------------

    def call(self, node: TSNode) -> Value | None:
        raise NotImplementedError

    def read_var(self, name: str, node: TSNode) -> Var:
        raise NotImplementedError

    def assign(self, name: str, value: Value) -> None:
        raise NotImplementedError

    # -- entry points -------------------------------------------------------------------

    def expr(self, node: TSNode) -> Value:
        method = getattr(self, "_x_" + node.type, None)
        if method is None:
            raise self.error(node, f"unsupported expression ({node.type.replace('_', ' ')})",
                             EXPR_HINT)
        if self.depth >= MAX_NESTING:
            raise self.too_deep(node)
        self.depth += 1
        try:
            return self._finish(node, method(node))
        finally:
            self.depth -= 1

    def _finish(self, node: TSNode, value: Value | None) -> Value:
        """The checks and span bookkeeping of every lowered expression."""
        if value is None:
            raise self.error(node, "a void function call has no value", EXPR_HINT)
        if isinstance(value, Node) and value.op not in (Op.CONST, Op.INPUT, Op.UNIFORM) \
                and value not in self.spans:
            self.spans[value] = self.span(node)
        return value

    def effects(self, node: TSNode) -> bool:
        """`has_effects`, remembering effect-free subtrees (every part of one is effect-free
        too): a chain of 1000 `?:` is walked once, not once per `?:`."""
        start, end = node.start_byte, node.end_byte
        if any(a <= start and end <= b for a, b in self.pure_spans):
            return False
        found = has_effects(node, self.functions)
        if not found:
            self.pure_spans.append((start, end))
        return found

    def plain(self, node: TSNode) -> Node:
        """An expression whose value is a scalar, vector or matrix."""
        value = self.expr(node)
        if not isinstance(value, Node):
            raise self.error(node, f"expected a scalar, vector or matrix, got {type_of(value)}",
                             EXPR_HINT)
        return value

    def condition(self, node: TSNode) -> Node:
        value = self.plain(node)
        if value.type != BOOL:
            raise self.error(node, f"a condition must be a bool, got {value.type}",
                             "compare values to get a bool, e.g. x > 0.0")
        return value

    def const_int(self, node: TSNode) -> int:
        value = self.expr(node)
        if not (isinstance(value, Node) and value.op == Op.CONST
                and value.type in (INT, Type("uint"))):
            raise self.error(node, "expected a constant integer expression",
                             "array sizes must be integer literals or const int variables")
        return int(value.attr[0])

    def convert(self, value: Value, target: FType, node: TSNode, what: str = "value") -> Value:
        """`value` implicitly converted to `target` (or a diagnostic)."""
        src = type_of(value)
        if src == target:
            return value
        if isinstance(value, Node) and isinstance(target, Type) and can_convert(src, target):
            return converted(value, target.scalar)
        raise self.error(node, f"cannot use a {src} as a {what} of type {target}",
                         "convert explicitly, e.g. float(i) or vec3(x)")

    # -- leaves -------------------------------------------------------------------------

    def _x_number_literal(self, node: TSNode) -> Value:
        lit = text(node)
        cached = _LITERALS.get(lit)
        if cached is None:
            cached = _LITERALS[lit] = self._literal(lit, node)
        return cached

    def _literal(self, lit: str, node: TSNode) -> Node:
        low = lit.lower()
        if low.endswith(("lf",)):
            raise self.error(node, "double-precision literals are not supported",
                             "drop the 'lf' suffix")
        if low.startswith("0x"):
            unsigned = low.endswith("u")
            digits = low[2:-1] if unsigned else low[2:]
            return const(int(digits, 16), Type("uint") if unsigned else INT)
        body = lit[:-1] if low.endswith(("f", "u")) else lit
        if low.endswith("u"):
            return const(int(body, 8) if body.startswith("0") and len(body) > 1 else int(body),
                         Type("uint"))
        if low.endswith("f") or "." in body or "e" in body.lower():
            if not _FLOAT_LIT.match(body):
                raise self.error(node, f"bad number '{lit}'",
                                 "write floats as 1.0, .5, 1e3 or 2.0f")
            return const(float(body), Type("float"))
        if not body.isdigit():
            raise self.error(node, f"bad number '{lit}'", "write integers as 12, 0x1F or 12u")
        return const(int(body, 8) if body.startswith("0") and len(body) > 1 else int(body), INT)

    def _x_bool_literal(self, node: TSNode) -> Value:
        return const(text(node) == "true", BOOL)

    def _x_identifier(self, node: TSNode) -> Value:
        var = self.read_var(text(node), node)
        return zero(var.type) if var.value is None else var.value

    def _x_parenthesized_expression(self, node: TSNode) -> Value:
        while node.type == "parenthesized_expression":  # ((((x)))) without a call per level
            node = named_children(node)[-1]
        return self.expr(node)

    def _x_comma_expression(self, node: TSNode) -> Value:
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        assert left is not None and right is not None
        self._effect(left)
        return self.expr(right)

    def _effect(self, node: TSNode) -> None:
        """Lower an expression for its side effects (void calls allowed)."""
        method = getattr(self, "_x_" + node.type, None)
        if method is None:
            raise self.error(node, f"unsupported expression ({node.type.replace('_', ' ')})",
                             EXPR_HINT)
        method(node)

    # -- operators ----------------------------------------------------------------------

    def binary_op(self, op_text: str, a: Value, b: Value, node: TSNode) -> Value:
        if op_text in ("==", "!=") and not (isinstance(a, Node) and isinstance(b, Node)):
            if type_of(a) != type_of(b):
                raise self.error(node, f"'{op_text}' compares values of one type, got "
                                 f"{type_of(a)} and {type_of(b)}", EXPR_HINT)
            eq = equal_values(a, b)
            return eq if op_text == "==" else lnot(eq)
        if not (isinstance(a, Node) and isinstance(b, Node)):
            raise self.error(node, f"operator '{op_text}' needs plain values, got {type_of(a)} and "
                             f"{type_of(b)}", EXPR_HINT)
        if op_text in ("&&", "||"):
            for v in (a, b):
                if v.type != BOOL:
                    raise self.error(node,
                                     f"'{op_text}' needs two bools, got {a.type} and {b.type}",
                                     EXPR_HINT)
            return land(a, b) if op_text == "&&" else lor(a, b)
        op = BINARY.get(op_text)
        if op is None:
            raise self.error(node, f"unsupported operator '{op_text}'", EXPR_HINT)
        if (op not in (Op.SHL, Op.SHR) and a.type.scalar != b.type.scalar
                and a.type.scalar != "bool" and b.type.scalar != "bool"):
            target = common_scalar(a.type, b.type)
            a, b = converted(a, target), converted(b, target)
        try:
            return binary(op, a, b)
        except IRTypeError as exc:
            raise self.error(node, str(exc), EXPR_HINT) from None

    def _x_binary_expression(self, node: TSNode) -> Value:
        # `a + b + c + ...` parses left-deep; walk its left spine in a loop rather than
        # recursing once per operator (a 4000-term sum would overflow Python's stack).
        spine = [node]
        while (left := spine[-1].child_by_field_name("left")) is not None \
                and left.type == "binary_expression":
            spine.append(left)
        assert left is not None
        value = self.expr(left)
        for i, n in enumerate(reversed(spine)):
            value = self._binary_step(n, value)
            if i < len(spine) - 1:
                value = self._finish(n, value)
        return value

    def _binary_step(self, node: TSNode, a: Value) -> Value:
        """`a OP right` for a binary expression node whose left operand is `a`, already lowered."""
        right, op = node.child_by_field_name("right"), node.child_by_field_name("operator")
        assert right is not None and op is not None
        op_text = text(op)
        if op_text in ("&&", "||") and isinstance(a, Node) and a.op == Op.CONST and a.type == BOOL:
            # constant short circuit: the right side is not evaluated
            if bool(a.attr[0]) == (op_text == "||"):
                return a
        return self.binary_op(op_text, a, self.expr(right), op)

    def _x_unary_expression(self, node: TSNode) -> Value:
        op = node.child_by_field_name("operator")
        arg = node.child_by_field_name("argument")
        assert op is not None and arg is not None
        a = self.plain(arg)
        op_text = text(op)
        try:
            if op_text == "+":
                if not a.type.is_numeric:
                    raise IRTypeError(f"unary '+' needs a number, got {a.type}")
                return a
            if op_text == "!" and a.type == BOOL:
                return lnot(a)
            return unary({"-": "neg", "!": "not", "~": "bitnot"}[op_text], a)
        except IRTypeError as exc:
            raise self.error(node, str(exc), EXPR_HINT) from None

    def _x_conditional_expression(self, node: TSNode) -> Value:
        c_node, a_node, b_node = (node.child_by_field_name(f)
                                  for f in ("condition", "consequence", "alternative"))
        assert c_node is not None and a_node is not None and b_node is not None
        cond = self.condition(c_node)
        if is_true(cond):
            return self.expr(a_node)
        if is_false(cond):
            return self.expr(b_node)
        if self.effects(a_node) or self.effects(b_node):
            snap = self.frame.snapshot()
            a = self.expr(a_node)
            then_state = self.frame.snapshot()
            self.frame.restore(snap)
            b = self.expr(b_node)
            self.frame.merge(cond, then_state)
        else:
            a, b = self.expr(a_node), self.expr(b_node)
        ta, tb = type_of(a), type_of(b)
        if ta != tb:
            if can_convert(ta, tb):
                a = self.convert(a, tb, a_node)
            elif can_convert(tb, ta):
                b = self.convert(b, ta, b_node)
            else:
                raise self.error(node, f"both sides of '?:' must have one type, got {ta} and {tb}",
                                 EXPR_HINT)
        return select_value(cond, a, b)

    # -- access -------------------------------------------------------------------------

    def field_of(self, value: Value, field: str, node: TSNode) -> tuple[Value, Step]:
        if isinstance(value, StructVal):
            i = value.type.field_index(field)
            if i is None:
                raise self.error(node, f"struct {value.type.name} has no field '{field}'",
                                 f"its fields: {', '.join(n for n, _ in value.type.fields)}")
            return value.fields[i], ("field", i)
        if isinstance(value, Node) and value.type.cols == 1 and not value.type.is_array \
                and value.type.scalar in ("float", "int", "uint", "bool"):
            idx = swizzle_indices(field, value.type.n)
            if idx is not None:
                if value.type.is_scalar:  # GLSL 4.20 scalar swizzles, e.g. x.xxx
                    return (value if len(idx) == 1
                            else construct(value.type.with_n(len(idx)), [value])), \
                        ("swizzle", idx)
                return swizzle(value, idx), ("swizzle", idx)
        raise self.error(node, f"no field '{field}' on a {type_of(value)}",
                         "vectors have swizzles .xyzw/.rgba/.stpq; structs have their fields")

    def _x_field_expression(self, node: TSNode) -> Value:
        arg, field = node.child_by_field_name("argument"), node.child_by_field_name("field")
        assert arg is not None and field is not None
        return self.field_of(self.expr(arg), text(field), field)[0]

    def element(self, value: Value, idx: Node, node: TSNode) -> Value:
        if idx.type.scalar not in ("int", "uint") or not idx.type.is_scalar:
            raise self.error(node, f"an index must be an integer, got {idx.type}", EXPR_HINT)
        t = type_of(value)
        if isinstance(t, ArrayT):
            count = t.length
        elif isinstance(t, Type) and (t.is_matrix or t.is_vector or t.is_array):
            count = t.length or (t.cols if t.is_matrix else t.n)
        else:
            raise self.error(node, f"cannot index a {t}",
                             "arrays, vectors and matrices can be indexed")
        if idx.op == Op.CONST and not 0 <= int(idx.attr[0]) < count:
            raise self.error(node, f"index {idx.attr[0]} is out of range for a {t}",
                             f"indices run from 0 to {count - 1}")
        return index_value(value, idx)

    def _x_subscript_expression(self, node: TSNode) -> Value:
        arg, idx = node.child_by_field_name("argument"), node.child_by_field_name("index")
        assert arg is not None and idx is not None
        return self.element(self.expr(arg), self.plain(idx), idx)

    def _x_function_call(self, node: TSNode) -> Value | None:
        return self.call(node)

    # -- constructors -------------------------------------------------------------------

    def construct_value(self, t: FType, args: list[Value], arg_nodes: list[TSNode],
                        node: TSNode) -> Value:
        if isinstance(t, StructT):
            if len(args) != len(t.fields):
                raise self.error(node,
                                 f"struct {t.name} has {len(t.fields)} fields, got {len(args)} "
                                 "values", f"pass one value per field: {t.name}("
                                 f"{', '.join(n for n, _ in t.fields)})")
            return StructVal(t, tuple(self.convert(a, ft, an, f"field '{fn}'")
                                      for a, an, (fn, ft) in zip(args, arg_nodes, t.fields)))
        if isinstance(t, ArrayT):
            if len(args) != t.length:
                raise self.error(node, f"{t} needs {t.length} elements, got {len(args)}", EXPR_HINT)
            return ArrayVal(t,
                            tuple(self.convert(a, t.elem, an, "element")
                                  for a, an in zip(args, arg_nodes)))
        plain_args = []
        for a, an in zip(args, arg_nodes):
            if (not isinstance(a, Node) or not (a.type.is_numeric or a.type.scalar == "bool")
                    or a.type.is_array):
                raise self.error(an, f"cannot build a {t} from a {type_of(a)}", EXPR_HINT)
            plain_args.append(a)
        if not plain_args:
            raise self.error(node, f"{t}() needs arguments", EXPR_HINT)
        have = sum(a.type.components for a in plain_args)
        single = len(plain_args) == 1 and (plain_args[0].type.is_scalar or
                                           (t.is_matrix and plain_args[0].type.is_matrix))
        if not single:
            if have < t.components:
                raise self.error(node, f"{t} needs {t.components} components, got {have}",
                                 EXPR_HINT)
            if have - plain_args[-1].type.components >= t.components:
                raise self.error(node, f"too many arguments to {t}: {have} components for "
                                 f"{t.components}", EXPR_HINT)
        if t.is_matrix and any(a.type.is_matrix for a in plain_args) and not single:
            raise self.error(node, f"a matrix argument must be the only argument of {t}()",
                             EXPR_HINT)
        if t.is_matrix and single and plain_args[0].type.is_matrix and plain_args[0].type != t:
            return construct(t, _resized_columns(plain_args[0], t))
        return construct(t, plain_args)


def _resized_columns(m: Node, t: Type) -> list[Node]:
    """The columns of `t(m)` for a matrix `m` of another size: GLSL copies the overlap and
    fills the rest from the identity (explicit, so the IR needs no resize rule)."""
    src = m.type
    cols = []
    for c in range(t.cols):
        if c < src.cols:
            col = index_value(m, const(c, INT))
            assert isinstance(col, Node)
            if src.n >= t.n:
                cols.append(col if src.n == t.n else swizzle(col, tuple(range(t.n))))
            else:
                fill = [const(1.0 if r == c else 0.0, Type("float")) for r in range(src.n, t.n)]
                cols.append(construct(Type("float", t.n), [col, *fill]))
        else:
            cols.append(const(tuple(1.0 if r == c else 0.0 for r in range(t.n)),
                              Type("float", t.n)))
    return cols
