"""Variables, scopes and the control-flow state of one inlined function call.

Locals are SSA values: a variable maps to its current value and an assignment replaces it.
Control flow that cannot be decided at compile time is carried by flags stored as ordinary
variables (`$ret` and `$retval` in the function's scope, `$brk`/`$cont` in a loop's scope,
`$brk` and `$nocase` (no case label matched yet) in a switch's scope), so the snapshot and merge of
an `if` treat them like any user variable. A statement runs under the *active* predicate (not
returned, broken or continued); writes under a predicate that is not constant become
`select(active, new, old)`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

from bandlimit.front.glsl.values import FType, Value, select_value
from bandlimit.ir import BOOL, Node, bconst
from bandlimit.ir.build import binary, unary
from bandlimit.ir.ops import Op

VarKind = Literal["var", "const", "uniform", "input", "readonly"]

RET, RETVAL, BRK, CONT, NOCASE = "$ret", "$retval", "$brk", "$cont", "$nocase"
TRUE, FALSE = bconst(True), bconst(False)


@dataclass(frozen=True, slots=True)
class Var:
    name: str
    type: FType
    value: Value | None  # None: declared, never written
    kind: VarKind = "var"


Scope = dict[str, Var]


def land(a: Node, b: Node) -> Node:
    """`a && b` with constant operands simplified away."""
    return _logic("and", a, b)


def lor(a: Node, b: Node) -> Node:
    """`a || b` with constant operands simplified away."""
    return _logic("or", a, b)


def _logic(op: str, a: Node, b: Node) -> Node:
    identity = op == Op.AND  # true is the identity of && and absorbs ||; false the reverse
    for const, other in ((a, b), (b, a)):
        if const.op == Op.CONST:
            return other if bool(const.attr[0]) == identity else (FALSE if identity else TRUE)
    return a if a is b else binary(op, a, b)


def lnot(a: Node) -> Node:
    if a.op == Op.NOT:
        return a.args[0]
    return unary("not", a)


@dataclass
class Frame:
    """One inlined function invocation: its scopes (scopes[0] is the shared global scope)
    and the predicate of the caller at the call (applies to writes of globals)."""

    name: str
    scopes: list[Scope]
    outer_active: Node = TRUE
    unmasked: list[Scope] = field(default_factory=list)  # loop scopes whose updates skip masks

    def lookup(self, name: str) -> tuple[Scope, Var] | None:
        for scope in reversed(self.scopes):
            var = scope.get(name)
            if var is not None:
                return scope, var
        return None

    def flag(self, name: str) -> Node:
        for scope in reversed(self.scopes):
            var = scope.get(name)
            if var is not None:
                assert isinstance(var.value, Node)
                return var.value
        return FALSE

    def local_active(self, ignore: Var | None = None) -> Node:
        """Whether the current statement runs: not returned, not broken or continued in any
        enclosing loop of this function (`ignore`: leave out that flag)."""
        out = TRUE
        for scope in self.scopes[1:]:
            for flag in (RET, BRK, CONT, NOCASE):
                var = scope.get(flag)
                if var is not None and var is not ignore:
                    assert isinstance(var.value, Node)
                    if var.value.op != Op.CONST or var.value.attr[0]:
                        out = land(out, lnot(var.value))
        return out

    def set_flag(self, name: str, value: Node) -> None:
        for scope in reversed(self.scopes):
            if name in scope:
                scope[name] = replace(scope[name], value=value)
                return
        raise KeyError(name)

    def raise_flag(self, name: str, when: Node = TRUE) -> None:
        """Set loop/return flag `name` wherever this statement is active (and `when` holds).
        `flag || (active && when)` where active includes `!flag` is `flag || (others && when)`."""
        found = self.lookup(name)
        assert found is not None
        var = found[1]
        self.set_flag(name, lor(self.flag(name), land(self.local_active(ignore=var), when)))

    def write(self, name: str, value: Value) -> None:
        """Assign `value` to variable `name` under the active predicate."""
        found = self.lookup(name)
        assert found is not None, name
        scope, var = found
        pred = TRUE if any(scope is s for s in self.unmasked) else self.local_active()
        if scope is self.scopes[0]:
            pred = land(self.outer_active, pred)
        if var.value is not None and not (pred.op == Op.CONST and pred.attr[0]):
            value = select_value(pred, value, var.value)
        scope[name] = replace(var, value=value)

    def snapshot(self) -> list[Scope]:
        return [dict(s) for s in self.scopes]

    def restore(self, snap: list[Scope]) -> None:
        for scope, saved in zip(self.scopes, snap):
            scope.clear()
            scope.update(saved)

    def merge(self, cond: Node, then_state: list[Scope]) -> None:
        """After lowering the else branch in place: every variable becomes
        `cond ? then : else` where the branches differ."""
        for scope, then_scope in zip(self.scopes, then_state):
            for name, var in scope.items():
                then_var = then_scope.get(name)
                if then_var is None:  # first seen in the else branch (an implicit uniform)
                    continue
                tv = then_var.value
                ev = var.value
                if tv is ev:
                    continue
                if tv is None or ev is None:
                    merged = tv if ev is None else ev
                else:
                    merged = select_value(cond, tv, ev)
                scope[name] = replace(var, value=merged)


def is_true(node: Node) -> bool:
    return node.op == Op.CONST and node.type == BOOL and bool(node.attr[0])


def is_false(node: Node) -> bool:
    return node.op == Op.CONST and node.type == BOOL and not node.attr[0]
