"""The band-limited GLSL helpers: real `.glsl` files in `helpers/`, one per helper, written once
for a generic float type and instantiated here for float, vec2, vec3 and vec4.

File format (`helpers/bl_NAME.glsl`):

- a leading block of `//` comments describing the helper; inside it, `// requires: bl_a bl_b`
  names the helpers it calls, and `// generic: no` marks a file whose text already holds every
  overload (it is emitted once, verbatim);
- then GLSL written with three placeholders: `T` the float type (float, vec2, vec3, vec4),
  `BT` its bool type, and `P` a parameter that may be T or a plain float (GLSL's
  `step(float, vecN)`, `clamp(vecN, float, float)`, `mod(vecN, float)` … overloads). A
  vector instantiation of a file using `P` is emitted twice, once with each;
- a line ending in `// scalar` is kept in the float instantiation only, one ending in
  `// vector` in the vector ones only (the marker itself is dropped): a two-regime helper
  takes one branch per call where its footprint is one number, and mixes the two regimes only
  where a vector's components straddle the switch.

The footprint `w` always has type `T` (componentwise); the compiler broadcasts a scalar one.
The text is the same for GLSL 3.30 core and GLSL ES 3.00 (no implicit int → float
conversions, no `f` suffixes, `mix(T, T, BT)` selects), and deterministic: dependencies first,
in depth-first order over sorted names. Comments are kept in the float instantiation only.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable
from dataclasses import dataclass
from importlib import resources

HELPER_DIR = "helpers"
TARGETS = ("glsl330", "es300")
TYPES = ("float", "vec2", "vec3", "vec4")
_BOOL = {"float": "bool", "vec2": "bvec2", "vec3": "bvec3", "vec4": "bvec4"}
_PLACEHOLDER = re.compile(r"\b(BT|T|P)\b")
_LINE_COMMENT = re.compile(r"\s*//.*$")
_ONLY = re.compile(r"\s*//\s*(scalar|vector)\s*$")


class UnknownHelper(ValueError):
    """A helper name with no file in `helpers/` (a bug in the caller: names come from rules)."""


@dataclass(frozen=True, slots=True)
class HelperFile:
    """One parsed helper file."""

    name: str
    doc: tuple[str, ...]  # the leading comment lines, without `requires:` / `generic:`
    requires: tuple[str, ...]
    generic: bool
    body: str  # the GLSL after the leading comment block

    def instantiate(self, ty: str, param: str, keep_comments: bool) -> str:
        """The body for float type `ty` with `P` = `param`."""
        subst = {"T": ty, "BT": _BOOL[ty], "P": param}
        text = _PLACEHOLDER.sub(lambda m: subst[m.group(1)], _only(self.body, ty == "float"))
        if not keep_comments:
            lines = (_LINE_COMMENT.sub("", line) for line in text.splitlines())
            text = "\n".join(line for line in lines if line.strip())
        return text.strip("\n") + "\n"

    @property
    def uses_param(self) -> bool:
        return re.search(r"\bP\b", self.body) is not None

    def source(self) -> str:
        """Every instantiation of this helper, under its doc comment."""
        parts = ["\n".join(self.doc)]
        if not self.generic:
            parts.append(self.body.strip("\n") + "\n")
            return "\n".join(parts)
        for ty in TYPES:
            params = [ty] if ty == "float" or not self.uses_param else [ty, "float"]
            for param in params:
                parts.append(self.instantiate(ty, param,
                                              keep_comments=ty == "float" and param == ty))
        return "\n".join(parts)


def _only(body: str, scalar: bool) -> str:
    """`body` without the lines marked for the other kind of type, and without the markers."""
    keep = "scalar" if scalar else "vector"
    lines = []
    for line in body.splitlines():
        marker = _ONLY.search(line)
        if marker is None:
            lines.append(line)
        elif marker.group(1) == keep:
            lines.append(line[:marker.start()])
    return "\n".join(lines)


def parse_helper(name: str, text: str) -> HelperFile:
    lines = text.splitlines()
    doc: list[str] = []
    requires: list[str] = []
    generic = True
    i = 0
    while i < len(lines) and lines[i].startswith("//"):
        content = lines[i][2:].strip()
        if content.startswith("requires:"):
            requires += content[len("requires:"):].split()
        elif content.startswith("generic:"):
            generic = content[len("generic:"):].strip() != "no"
        else:
            doc.append(lines[i])
        i += 1
    return HelperFile(name, tuple(doc), tuple(requires), generic, "\n".join(lines[i:]))


@functools.cache
def helper_files() -> dict[str, HelperFile]:
    """Every helper file, by helper name."""
    folder = resources.files("bandlimit.back.glsl").joinpath(HELPER_DIR)
    found: dict[str, HelperFile] = {}
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        if entry.name.endswith(".glsl"):
            name = entry.name[: -len(".glsl")]
            found[name] = parse_helper(name, entry.read_text(encoding="utf-8"))
    return found


def helper_names() -> tuple[str, ...]:
    return tuple(helper_files())


def dependency_order(names: Iterable[str]) -> tuple[str, ...]:
    """The named helpers and everything they require, dependencies first (deterministic)."""
    files = helper_files()
    ordered: list[str] = []
    state: dict[str, str] = {}

    def visit(name: str, chain: tuple[str, ...]) -> None:
        if name not in files:
            via = f" (required by {chain[-1]})" if chain else ""
            raise UnknownHelper(f"no GLSL helper {name!r}{via}; known: {', '.join(files)}")
        if state.get(name) == "done":
            return
        if state.get(name) == "open":
            raise UnknownHelper(f"helper dependency cycle: {' -> '.join((*chain, name))}")
        state[name] = "open"
        for dep in sorted(files[name].requires):
            visit(dep, (*chain, name))
        state[name] = "done"
        ordered.append(name)

    for name in sorted(set(names)):
        visit(name, ())
    return tuple(ordered)


def helper_source(names: Iterable[str], target: str = "glsl330") -> str:
    """GLSL text of the named helpers and their dependencies, each for float, vec2-4."""
    if target not in TARGETS:
        raise ValueError(f"unknown GLSL target {target!r}; expected one of {', '.join(TARGETS)}")
    files = helper_files()
    return "\n".join(files[name].source() for name in dependency_order(names))
