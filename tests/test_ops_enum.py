"""The op enum: members are the op strings, and an unknown op string is refused."""

from __future__ import annotations

import pytest

from bandlimit.ir import FLOAT, Node, Op, fconst
from bandlimit.ir.ops import ALL_OPS


def test_members_are_their_strings_so_string_built_nodes_match() -> None:
    x = fconst(2.0)
    assert Node("mul", FLOAT, (x, x)) is Node(Op.MUL, FLOAT, (x, x))
    assert Node("mul", FLOAT, (x, x)).op == Op.MUL
    assert {str(o) for o in Op} == set(ALL_OPS)


def test_a_typoed_op_string_is_refused_with_its_name() -> None:
    x = fconst(2.0)
    with pytest.raises(ValueError, match="unknown IR op 'mull'"):
        Node("mull", FLOAT, (x, x))


def test_a_typoed_member_fails_at_first_use() -> None:
    with pytest.raises(AttributeError):
        getattr(Op, "CAL")
