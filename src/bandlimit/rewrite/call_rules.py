"""Which rule band-limits a call, as data: the GLSL built-in, conditions on its arguments, the
rule-table entry to use and the expression whose footprint is the helper's `w`.

A helper takes the call's GLSL arguments in order and `w` last (`bl_step(edge, x, w)`). The
non-smoothed arguments of most rules must be uniform over the image (constants or uniforms):
`mod(x, c)`, `clamp(x, lo, hi)`, `smoothstep(e0, e1, x)`, `min(x, c)`. `step(edge, x)` may vary in
both: it is `step(0, x − edge)`, so its footprint is that of `x − edge`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.rewrite.table import in_table1

Varies = Callable[[Node], bool]


@dataclass(frozen=True)
class CallRule:
    """`call` → `rule` when `applies(args, varies)`; `smooth(args)` is the footprint's argument;
    `helper_args(args)` reorders arguments where the rule's helper wants it (min/max)."""

    call: str
    rule: str
    applies: Callable[[Sequence[Node], Varies], bool]
    smooth: Callable[[Sequence[Node], Varies], Node]
    helper_args: Callable[[Sequence[Node], Varies], Sequence[Node]] = lambda args, varies: args


def _first(args: Sequence[Node], varies: Varies) -> Node:
    return args[0]


def _only_first_varies(args: Sequence[Node], varies: Varies) -> bool:
    return varies(args[0]) and not any(varies(a) for a in args[1:])


def _always(args: Sequence[Node], varies: Varies) -> bool:
    return varies(args[0])


def _is_const(node: Node, value: float) -> bool:
    return ir.splat_value(node) == value


def _saturate(args: Sequence[Node], varies: Varies) -> bool:
    return varies(args[0]) and _is_const(args[1], 0.0) and _is_const(args[2], 1.0)


def _power(k: float) -> Callable[[Sequence[Node], Varies], bool]:
    return lambda args, varies: varies(args[0]) and _is_const(args[1], k)


def _one_side_varies(args: Sequence[Node], varies: Varies) -> bool:
    return varies(args[0]) != varies(args[1])


def _varying_first(args: Sequence[Node], varies: Varies) -> Sequence[Node]:
    # min and max commute: the helper takes the varying argument first.
    a, b = args
    return (a, b) if varies(a) else (b, a)


def _step_smooth(args: Sequence[Node], varies: Varies) -> Node:
    edge, x = args
    return ir.sub(x, edge) if edge.type == x.type or edge.type.is_scalar else x


def _step_varies(args: Sequence[Node], varies: Varies) -> bool:
    return varies(args[0]) or varies(args[1])


CALL_RULES: tuple[CallRule, ...] = (
    CallRule("floor", "floor", _always, _first),
    CallRule("ceil", "ceil", _always, _first),
    CallRule("trunc", "trunc", _always, _first),
    CallRule("fract", "fract", _always, _first),
    CallRule("abs", "abs", _always, _first),
    CallRule("sin", "sin", _always, _first),
    CallRule("cos", "cos", _always, _first),
    CallRule("step", "step", _step_varies, _step_smooth),
    CallRule("clamp", "saturate", _saturate, _first, lambda a, v: a[:1]),
    CallRule("clamp", "clamp", _only_first_varies, _first),
    CallRule("round", "round", _always, _first),
    CallRule("sign", "sign", _always, _first),
    CallRule("exp", "exp", _always, _first),
    CallRule("mod", "mod", _only_first_varies, _first),
    CallRule("smoothstep", "smoothstep", lambda a, v: v(a[2]) and not v(a[0]) and not v(a[1]),
             lambda args, varies: args[2]),
    CallRule("min", "min", _one_side_varies, lambda a, v: _varying_first(a, v)[0], _varying_first),
    CallRule("max", "max", _one_side_varies, lambda a, v: _varying_first(a, v)[0], _varying_first),
    CallRule("pow", "square", _power(2.0), _first, lambda a, v: a[:1]),
    CallRule("pow", "cube", _power(3.0), _first, lambda a, v: a[:1]),
    CallRule("pow", "pow4", _power(4.0), _first, lambda a, v: a[:1]),
)

CALLS_WITH_RULES = frozenset(r.call for r in CALL_RULES)


def match_call(node: Node, varies: Varies, table1_only: bool = False) -> CallRule | None:
    """The first rule that band-limits this call node, or None."""
    if node.op != "call" or node.type.scalar != "float":
        return None
    for rule in CALL_RULES:
        if rule.call == node.attr and (not table1_only or in_table1(rule.rule)) and rule.applies(node.args, varies):
            return rule
    return None
