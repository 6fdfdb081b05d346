"""Lowering statements: declarations, `if/else` as merged branches, loops unrolled by
constant folding, `return`/`break`/`continue` as flags, and user functions inlined.

A loop runs its body once per iteration with the induction variables folded to constants;
it ends when its condition folds to false or every path has left it. A data-dependent exit
(`if (d < eps) break;`, or a condition with a dynamic part) only masks the later iterations.
A loop whose constant state stops changing can never end, which is reported at once.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace

from bandlimit.front.glsl.calls import CallLowerer, FuncDef
from bandlimit.front.glsl.loopexit import ExitFolder
from bandlimit.front.glsl.parse import TSNode
from bandlimit.front.glsl.scope import (
    BRK,
    CONT,
    FALSE,
    NOCASE,
    RET,
    RETVAL,
    TRUE,
    Frame,
    Scope,
    Var,
    is_false,
    is_true,
    land,
    lnot,
    lor,
)
from bandlimit.front.glsl.typenames import MAX_NESTING, named_children, text
from bandlimit.front.glsl.values import FType, StructVal, Value, zero
from bandlimit.ir import BOOL, INT, SAMPLER2D, UINT, Node
from bandlimit.ir.ops import Op

MAX_ITERATIONS = 4096  # per loop
MAX_TOTAL_ITERATIONS = 4096  # over the whole shader (nested loops, inlined calls): unrolling
# 65 536 iterations took 17 s of CPU in `check` (issue 17, the CLI fuzz target), 4096 about 4 s
MAX_CALL_DEPTH = 64
LOOP_HINT = (f"loops are unrolled: give each a compile-time bound of at most {MAX_ITERATIONS} "
             f"iterations, e.g. for (int i = 0; i < 64; i++) {{ if (done) break; }}")
STMT_HINT = ("supported statements: declarations, expressions, if/else, for/while/do loops with "
             "constant bounds, break, continue, return")
UNIFORM_HINT = ("uniforms may be float, int, uint, bool, vectors, matrices or sampler2D; "
                "uniform arrays, structs and blocks are not supported")


@dataclass(frozen=True)
class Declarator:
    """One name of a declaration list (`const float a = 1.0, b[2];`), global or local."""

    node: TSNode
    name_node: TSNode
    base: FType  # the list's type, before this name's own array specifiers
    quals: tuple[str, ...]  # the list's storage qualifiers (`const`, `uniform`, `out`, ...)
    type_node: TSNode | None  # the type written on this declarator (only the first has one)
    specs: tuple[TSNode, ...]  # this name's array specifiers
    value_node: TSNode | None

    @property
    def name(self) -> str:
        return text(self.name_node)

    @property
    def where(self) -> TSNode:
        """Where a qualifier error points: the written type, else the declarator."""
        return self.type_node or self.node


class StmtLowerer(CallLowerer):
    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.call_stack: list[FuncDef] = []  # the definitions being inlined, outermost first
        self.total_iterations = 0
        self.names: dict[Node, str] = {}

    # -- variables ----------------------------------------------------------------------

    def assign(self, name: str, value: Value) -> None:
        self.frame.write(name, value)
        found = self.frame.lookup(name)
        assert found is not None
        self.name_value(name, found[1].value)

    def name_value(self, name: str, value: Value | None) -> None:
        if isinstance(value, Node):
            if value.op not in (Op.CONST, Op.INPUT, Op.UNIFORM):
                self.names.setdefault(value, name)
        elif isinstance(value, StructVal):
            for (fname, _), fv in zip(value.type.fields, value.fields):
                self.name_value(f"{name}_{fname}", fv)

    def check_undeclared(self, name: str, node: TSNode) -> None:
        if name in self.frame.scopes[-1] and not name.startswith("$"):
            raise self.error(node, f"'{name}' is already declared in this scope",
                             "use another name, or assign to the existing variable")

    def declare(self, name: str, t: FType, value: Value | None, kind: str, node: TSNode) -> None:
        self.check_undeclared(name, node)
        self.frame.scopes[-1][name] = Var(name, t, value, kind)  # type: ignore[arg-type]
        self.name_value(name, value)

    # -- declaration lists (global and local) -------------------------------------------

    def declarators(self, declarator_list: TSNode) -> Iterator[Declarator]:
        """The names of a declaration list, lazily: an initializer may read an earlier name
        (`float a = 1.0, b = a;`), so each is declared before the next is read."""
        base: FType | None = None
        quals: tuple[str, ...] = ()
        for decl in named_children(declarator_list):
            type_node = decl.child_by_field_name("type") or next(
                (c for c in decl.children if c.type == "type"), None)
            if type_node is not None:  # written once, it holds for every later name
                base = self.type_of_type_node(type_node)
                quals = tuple(self.qualifiers(type_node))
            assert base is not None
            name_node = decl.child_by_field_name("name")
            if name_node is None:
                continue  # a bare struct definition
            specs = tuple(c for c in decl.children if c.type == "array_specifier")
            yield Declarator(decl, name_node, base, quals, type_node, specs,
                             decl.child_by_field_name("value"))

    def reject_qualifiers(self, d: Declarator, where: str, hint: str) -> None:
        bad = [q for q in d.quals if q != "const"]
        if bad:
            raise self.error(d.where, f"'{bad[0]}' is not allowed on a {where} variable", hint)

    def variable(self, d: Declarator) -> tuple[FType, Value | None]:
        """The type and converted initial value of a variable, global or local: an unsized
        array takes its initializer's size; a sampler or a const without a value is an error."""
        value = self.expr(d.value_node) if d.value_node is not None else None
        sizes = [len(value.elems)] if value is not None and hasattr(value, "elems") else None
        t = self.with_arrays(d.base, list(d.specs), sizes)
        if t == SAMPLER2D:
            raise self.error(d.name_node, "samplers must be uniforms", UNIFORM_HINT)
        if value is not None:
            value = self.convert(value, t, d.value_node, "initializer")  # type: ignore[arg-type]
        elif "const" in d.quals:
            raise self.error(d.name_node, f"const '{d.name}' needs an initializer",
                             "write e.g. const float k = 2.0;")
        return t, value

    # -- statements ---------------------------------------------------------------------

    def block(self, node: TSNode, new_scope: bool = True) -> None:
        if new_scope:
            self.frame.scopes.append({})
        try:
            items = node.children
            if node.type == "compound_statement":
                lists = [c for c in node.children if c.type == "statement_list"]
                items = lists[0].children if lists else []
            for stmt in items:
                if not stmt.is_named or stmt.type == "comment":
                    continue
                if is_false(self.frame.local_active()):
                    break  # every path has returned or left the loop: the rest is dead code
                self.statement(stmt)
        finally:
            if new_scope:
                self.frame.scopes.pop()

    def statement(self, node: TSNode) -> None:
        if self.depth >= MAX_NESTING:
            raise self.too_deep(node)
        self.depth += 1
        try:
            self._statement(node)
        finally:
            self.depth -= 1

    def _statement(self, node: TSNode) -> None:
        kind = node.type
        if kind == "compound_statement":
            self.block(node)
        elif kind == "expression_statement":
            for child in named_children(node):
                self._effect(child)
        elif kind == "local_declaration":
            self.local_declaration(node)
        elif kind == "declaration":
            self.local_declaration(node)
        elif kind == "if_statement":
            self.if_statement(node)
        elif kind in ("for_statement", "while_statement", "do_statement"):
            self.loop(node)
        elif kind == "return_statement":
            self.return_statement(node)
        elif kind in ("break_statement", "continue_statement"):
            flag = BRK if kind == "break_statement" else CONT
            if self.frame.lookup(flag) is None:
                raise self.error(node, f"'{text(node.children[0])}' outside a loop", STMT_HINT)
            self.frame.raise_flag(flag)
        elif kind in ("discard_statement", "terminate_invocation_statement", "demote_statement"):
            raise self.error(node, f"'{text(node.children[0])}' is not supported",
                             "a band-limited shader needs a value at every pixel: return a colour "
                             "(e.g. vec4(0.0)) instead of discarding")
        elif kind == "switch_statement":
            self.switch_statement(node)
        else:
            raise self.error(node, f"unsupported statement ({kind.replace('_', ' ')})", STMT_HINT)

    def local_declaration(self, node: TSNode) -> None:
        dl = next((c for c in node.children if c.type == "declarator_list"), None)
        if dl is None:
            if any(c.type == "precision_qualifier" for c in node.children):
                return  # `precision highp float;` has no effect on values
            raise self.error(node, "unsupported declaration", STMT_HINT)
        for d in self.declarators(dl):
            self.reject_qualifiers(d, "local",
                                   "locals may be const; uniforms and outputs are "
                                   "declared globally")
            t, value = self.variable(d)
            self.declare(d.name, t, value, "const" if "const" in d.quals else "var", d.name_node)

    def if_statement(self, node: TSNode) -> None:
        cond_node = node.child_by_field_name("condition")
        then_node = node.child_by_field_name("consequence")
        else_clause = node.child_by_field_name("alternative")
        assert cond_node is not None and then_node is not None
        if cond_node.type == "condition":
            cond_node = named_children(cond_node)[-1]
        cond = self.condition(cond_node)
        else_node = named_children(else_clause)[-1] if else_clause is not None else None
        if is_true(cond) or is_false(cond):
            chosen = then_node if is_true(cond) else else_node
            if chosen is not None:
                self.sub_statement(chosen)
            return
        snap = self.frame.snapshot()
        self.sub_statement(then_node)
        then_state = self.frame.snapshot()
        self.frame.restore(snap)
        if else_node is not None:
            self.sub_statement(else_node)
        self.frame.merge(cond, then_state)
        for scope in self.frame.scopes:
            for name, var in scope.items():
                if not name.startswith("$"):
                    self.name_value(name, var.value)

    def sub_statement(self, node: TSNode) -> None:
        """A branch or loop body: its own scope even without braces."""
        self.frame.scopes.append({})
        try:
            self.statement(node)
        finally:
            self.frame.scopes.pop()

    def return_statement(self, node: TSNode) -> None:
        found = self.frame.lookup(RETVAL)
        assert found is not None
        ret_var = found[1]
        values = named_children(node)
        if ret_var.type is None and values:
            raise self.error(values[0],
                             f"'{self.frame.name}' returns void; it cannot return a value",
                             "drop the value, or declare the function with a return type")
        if ret_var.type is not None:
            if not values:
                raise self.error(node, f"'{self.frame.name}' must return a {ret_var.type}",
                                 f"write return <{ret_var.type} value>;")
            value = self.convert(self.expr(values[0]), ret_var.type, values[0], "return value")
            self.frame.write(RETVAL, value)
        self.frame.raise_flag(RET)

    def switch_statement(self, node: TSNode) -> None:
        """Cases fall through: a statement runs once a label has matched (`$nocase` false)
        and until a `break`; both are flags, so a constant selector folds every label."""
        sel_node = node.child_by_field_name("condition")
        assert sel_node is not None
        sel = self.plain(sel_node)
        if sel.type not in (INT, UINT):
            raise self.error(sel_node, f"a switch selector must be an int or uint, got {sel.type}",
                             STMT_HINT)
        lists = [c for c in node.children if c.type == "statement_list"]
        items = ([c for c in lists[0].children if c.is_named and c.type != "comment"]
                 if lists else [])
        matches = []
        for item in items:
            value = item.child_by_field_name("value") if item.type == "case_label" else None
            if value is not None:
                matches.append(self.binary_op("==", sel,
                                              self.convert(self.plain(value), sel.type, value),
                                              value))
        any_case = FALSE
        for m in matches:
            any_case = lor(any_case, m)  # type: ignore[arg-type]
        scope: Scope = {BRK: Var(BRK, BOOL, FALSE), NOCASE: Var(NOCASE, BOOL, TRUE)}
        self.frame.scopes.append(scope)
        try:
            k = 0
            for item in items:
                if item.type == "case_label":
                    is_case = item.child_by_field_name("value") is not None
                    hit = matches[k] if is_case else lnot(any_case)
                    k += is_case
                    nocase = scope[NOCASE].value
                    scope[NOCASE] = replace(scope[NOCASE],
                                            value=land(nocase, lnot(hit)))  # type: ignore[arg-type]
                elif not is_false(self.frame.local_active()):
                    self.statement(item)
        finally:
            self.frame.scopes.pop()

    # -- loops --------------------------------------------------------------------------

    def loop(self, node: TSNode) -> None:
        frame = self.frame
        loop_scope: Scope = {BRK: Var(BRK, BOOL, FALSE), CONT: Var(CONT, BOOL, FALSE)}
        frame.scopes.append(loop_scope)
        try:
            init = node.child_by_field_name("initializer")
            if init is not None:
                self.statement(init)
            cond_node = node.child_by_field_name("condition")
            if cond_node is not None and cond_node.type == "condition":
                cond_node = named_children(cond_node)[-1]
            update = node.child_by_field_name("update")
            body = node.child_by_field_name("body")
            assert body is not None
            count = 0
            ever_const = cond_node is None
            previous: dict[tuple[int, str], Node] | None = None
            exits = ExitFolder()
            while True:
                _assume_staying(frame, loop_scope, exits)
                if count > 0 or node.type != "do_statement":
                    if cond_node is not None:
                        cond = self.condition(cond_node)
                        if cond.op != Op.CONST:
                            cond = exits.fold(cond)
                        if is_false(cond):
                            break
                        if not is_true(cond):  # a data-dependent exit masks the rest
                            if count == 0 and not self._has_bound(cond_node, body):
                                raise self.error(cond_node,
                                                 "loop bound is not a compile-time constant",
                                                 LOOP_HINT)
                            frame.raise_flag(BRK, lnot(cond))
                        else:
                            ever_const = True
                    if is_false(frame.local_active()):
                        break
                state = _constant_state(frame, exits)
                if previous is not None and state == previous:
                    raise self.error(cond_node or node.children[0],
                                     "loop bound is not a compile-time constant", LOOP_HINT)
                previous = state
                count += 1
                self._check_iterations(node, cond_node, count, ever_const)
                self.sub_statement(body)
                loop_scope[CONT] = replace(loop_scope[CONT], value=FALSE)
                if update is not None and not is_false(frame.local_active()):
                    frame.unmasked.append(loop_scope)
                    try:
                        self._effect(update)
                    finally:
                        frame.unmasked.pop()
                if is_false(frame.local_active()):
                    break
        finally:
            frame.scopes.pop()

    def _check_iterations(self, node: TSNode, cond_node: TSNode | None, count: int,
                          ever_const: bool) -> None:
        """Count one more iteration of loop `node` (its `count`th) against both limits."""
        self.total_iterations += 1
        if count > MAX_ITERATIONS:
            if not ever_const:
                raise self.error(cond_node or node.children[0],
                                 "loop bound is not a compile-time constant", LOOP_HINT)
            raise self.error(node.children[0], f"loop runs more than {MAX_ITERATIONS} iterations",
                             LOOP_HINT)
        if self.total_iterations > MAX_TOTAL_ITERATIONS:
            raise self.error(node.children[0], f"the shader unrolls more than "
                             f"{MAX_TOTAL_ITERATIONS} loop iterations in total", LOOP_HINT)

    def _has_bound(self, cond_node: TSNode, body: TSNode) -> bool:
        """Whether a loop whose condition is dynamic can still have a compile-time bound: a
        constant conjunct (`i < 64 && d > eps`), or a break/return in the body."""
        if (_contains(body, ("break_statement", "return_statement"))
                or self.effects(cond_node)):
            return True
        return any(self.condition(c).op == Op.CONST for c in _conjuncts(cond_node))

    # -- functions ----------------------------------------------------------------------

    def inline(self, fn: FuncDef, args: list[Value | None],
               node: TSNode) -> tuple[Value | None, list[Value]]:
        # a definition, not a name: an overload may call another overload of its name
        first = next((i for i, f in enumerate(self.call_stack) if f is fn), None)
        if first is not None:
            chain = " -> ".join(f.name for f in [*self.call_stack[first:], fn])
            raise self.error(node, f"recursive call of '{fn.name}' ({chain})",
                             "GLSL has no recursion; rewrite it as a loop with a constant bound")
        if len(self.call_stack) >= MAX_CALL_DEPTH:
            raise self.error(node, f"function calls nest deeper than {MAX_CALL_DEPTH}", STMT_HINT)
        params: Scope = {}
        for p, a in zip(fn.params, args):
            params[p.name] = Var(p.name, p.type, a, "readonly" if p.const else "var")
        params[RET] = Var(RET, BOOL, FALSE)
        params[RETVAL] = Var(RETVAL, fn.ret, None)  # type: ignore[arg-type]
        caller = self.frame
        outer = (land(caller.outer_active, caller.local_active()) if caller.scopes[1:]
                 else caller.outer_active)
        self.frame = Frame(fn.name, [caller.scopes[0], params], outer)
        self.call_stack.append(fn)
        try:
            for p, a in zip(fn.params, args):
                self.name_value(p.name, a)
            self.block(fn.body)
        finally:
            self.call_stack.pop()
            self.frame = caller
        result = params[RETVAL].value
        if fn.ret is not None and result is None:
            name = fn.name_node
            raise self.error(name, f"function '{fn.name}' never returns a value",
                             f"end it with return <{fn.ret} value>;")
        finals = [params[p.name].value if params[p.name].value is not None else zero(p.type)
                  for p in fn.params]
        return result, finals  # type: ignore[return-value]


def _conjuncts(node: TSNode) -> list[TSNode]:
    """The operands of a chain of `&&` (through parentheses)."""
    if node.type == "parenthesized_expression":
        return _conjuncts(named_children(node)[-1])
    op = node.child_by_field_name("operator")
    if node.type == "binary_expression" and op is not None and text(op) == "&&":
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        assert left is not None and right is not None
        return _conjuncts(left) + _conjuncts(right)
    return [node]


def _contains(node: TSNode, kinds: tuple[str, ...]) -> bool:
    return node.type in kinds or any(_contains(c, kinds) for c in node.children)


def _assume_staying(frame: Frame, loop_scope: Scope, exits: ExitFolder) -> None:
    """Tell `exits` the flags that are false on every path still in this loop (see loopexit)."""
    for scope in frame.scopes[1:]:
        for flag in (BRK, RET, NOCASE, CONT):
            var = scope.get(flag)
            if var is not None and not (flag == CONT and scope is loop_scope):
                assert isinstance(var.value, Node)
                exits.assume_false(var.value)


def _constant_state(frame: Frame, exits: ExitFolder) -> dict[tuple[int, str], Node]:
    """The variables that are constants on the paths still looping; when this repeats from
    one iteration to the next, the loop can never reach a constant exit."""
    out = {}
    for k, scope in enumerate(frame.scopes):
        for name, var in scope.items():
            v = var.value
            if isinstance(v, Node):
                if v.op != Op.CONST:
                    v = exits.fold(v, budget=64)
                if v.op == Op.CONST:
                    out[(k, name)] = v
    return out
