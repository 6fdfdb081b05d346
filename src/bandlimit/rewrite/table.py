"""Helper names for rules: the bridge from a site's rule to the rule table's GLSL helper."""

from __future__ import annotations

DEFAULT_FRACT = "fract"


def helper_name(rule: str, fract_variant: str | None = None) -> str:
    """`bl_floor` for rule `floor`; `fract` picks the variant (`bl_fract_box`, ...)."""
    if rule == "fract" and fract_variant:
        return f"bl_fract_{fract_variant}"
    return f"bl_{rule}"
