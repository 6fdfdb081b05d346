"""Variable names for emitted GLSL: the user's where possible, never a clash.

The front end records the user's name of each SSA value (`Program.names`); several values
often share one (`p` reassigned in a loop), so the second becomes `p_1`, the third `p_2`.
Names that GLSL forbids or that belong to someone else (keywords, built-in functions, the
`gl_`/`bl_` prefixes, our own `_t<N>` temporaries) get a `v_` prefix or a suffix. Everything
is a pure function of the order of requests, so the same program always gets the same names.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from bandlimit.back.glsl.keywords import RESERVED_PREFIXES, is_reserved

_NOT_IDENT = re.compile(r"[^A-Za-z0-9_]+")
_UNDERSCORES = re.compile(r"__+")


def sanitize(hint: str) -> str | None:
    """An identifier close to `hint` that GLSL accepts and no one else owns, or None."""
    name = _UNDERSCORES.sub("_", _NOT_IDENT.sub("_", hint)).strip("_")
    if not name:
        return None
    if name[0].isdigit() or name.startswith(RESERVED_PREFIXES):
        name = "v_" + name
    return name


class Namer:
    """Hands out unique identifiers within one GLSL scope (plus the globals it sees)."""

    def __init__(self, reserved: Iterable[str] = ()) -> None:
        self._taken: set[str] = set(reserved)
        self._next_temp = 0
        # base -> the first suffix not yet known to be taken: names are never given back, so
        # `base_1 .. base_{k-1}` stay taken and the next search starts at k (retrying from 1
        # made a shader with N values named `s` cost N² probes).
        self._next_suffix: dict[str, int] = {}

    def reserve(self, name: str) -> str:
        """Mark an exact name (a uniform, a parameter, a function) as used; returns it."""
        self._taken.add(name)
        return name

    def is_taken(self, name: str) -> bool:
        return name in self._taken

    def fresh(self, hint: str | None = None) -> str:
        """A new name: `hint` itself, `hint_1`, `hint_2`, ...; `_t<N>` without a usable hint."""
        base = sanitize(hint) if hint else None
        if base is None:
            while f"_t{self._next_temp}" in self._taken:
                self._next_temp += 1
            name = f"_t{self._next_temp}"
            self._next_temp += 1
            return self.reserve(name)
        if base not in self._taken and not is_reserved(base):
            return self.reserve(base)
        if is_reserved(f"{base}_1"):  # `bl`, `gl`: every suffixed name has a reserved prefix
            return self.fresh("v_" + base)
        k = self._next_suffix.get(base, 1)
        while (name := f"{base}_{k}") in self._taken or is_reserved(name):
            k += 1
        self._next_suffix[base] = k + 1
        return self.reserve(name)

    def scope(self) -> Namer:
        """A namer for a nested scope (a new function): sees every name taken so far."""
        child = Namer(self._taken)
        child._next_temp = self._next_temp
        child._next_suffix = dict(self._next_suffix)
        return child
