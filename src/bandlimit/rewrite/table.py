"""The bridge from a site's rule name to the rule table (`rules.py`): helper names, exactness."""

from __future__ import annotations

from bandlimit.rewrite.rules import RULES_BY_NAME, Rule


def table_rule(rule: str, fract_variant: str | None = None) -> Rule:
    """The rule-table record for a site's rule; `fract` picks the chosen variant."""
    if rule == "fract" and fract_variant:
        rule = f"fract_{fract_variant}"
    return RULES_BY_NAME[rule]


def helper_name(rule: str, fract_variant: str | None = None) -> str:
    """`bl_floor` for rule `floor`; `fract` picks the variant (`bl_fract_box`, ...)."""
    helper = table_rule(rule, fract_variant).helper
    if helper is None:
        raise ValueError(f"rule {rule!r} is linear and has no helper")
    return helper


def is_exact(rule: str, fract_variant: str | None = None) -> bool:
    return rule in RULES_BY_NAME and table_rule(rule, fract_variant).exact


def in_table1(rule: str) -> bool:
    return rule in RULES_BY_NAME and RULES_BY_NAME[rule].table1
