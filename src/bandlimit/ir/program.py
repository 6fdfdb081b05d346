"""A lowered shader: its entry point, inputs, uniforms and output expression."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Literal

from bandlimit.diagnostics import Span
from bandlimit.ir.node import Node
from bandlimit.ir.types import Type

EntryKind = Literal["shade", "mainImage", "main"]


@dataclass(frozen=True, slots=True)
class Varying:
    """A per-pixel input the host interpolates: a global `in`/`varying` of a plain fragment
    shader (`keyword` as written, with its interpolation qualifier if any), or the `vec3 p`
    parameter of `shade(vec3 p)` (`keyword` "param")."""

    name: str
    type: Type
    keyword: str = "in"
    interpolation: str = ""  # "smooth", "noperspective" or "" (flat inputs do not vary)


@dataclass(frozen=True, slots=True)
class Entry:
    """How the shader is called. `kind` is one of:

    - `shade`: `RET NAME(vec2 p)` or `RET NAME(vec3 p)` (a solid texture), RET
      float/vec3/vec4; `param` is the user's name for `p`.
    - `mainImage`: Shadertoy `void mainImage(out vec4 fragColor, in vec2 fragCoord)`;
      `param` is the name of the coordinate, `out_name` that of the colour.
    - `main`: a plain fragment shader reading `gl_FragCoord` and writing `gl_FragColor`
      or a declared `out vec4` (`out_name`); with `varyings` (its `in`/`varying` inputs, in
      declaration order) `param` is the varying the program is band-limited over (its
      spatial input) instead of `gl_FragCoord`.
    """

    kind: EntryKind
    name: str
    param: str
    result_type: Type
    out_name: str | None = None
    varyings: tuple[Varying, ...] = ()


@dataclass(frozen=True, slots=True)
class Uniform:
    name: str
    type: Type
    declared: bool = True  # False for Shadertoy's implicit iTime, iResolution, ...


@dataclass(frozen=True, slots=True)
class InlinedCall:
    """One call of a user function, inlined by the front end: the function's name and the
    argument values it was called with (None for `out` parameters and non-node values)."""

    name: str
    args: tuple[Node | None, ...]


@dataclass(frozen=True)
class Program:
    """The whole shader as one expression DAG.

    `input` is the spatial input node (`p`, `fragCoord` as vec2; `gl_FragCoord` as vec4; the
    chosen varying of a plain fragment shader with `in`/`varying` inputs) and
    `result` the value the entry point returns or writes. `spans` and `names` are side tables:
    where a node came from, and the user's variable name for it (a hint for the back end).
    `calls` maps the result of each inlined user-function call to that call (analyses that
    recognize a function's value, e.g. lattice noise, need it after inlining).
    """

    entry: Entry
    input: Node
    result: Node
    uniforms: tuple[Uniform, ...] = ()
    functions: tuple[str, ...] = ()
    version: str | None = None
    dialect: Literal["glsl330", "es300"] = "glsl330"
    spans: Mapping[Node, Span] = field(default_factory=dict)
    names: Mapping[Node, str] = field(default_factory=dict)
    output_decl: str | None = None  # the `out vec4 NAME;` declaration of a plain `main()` shader
    calls: Mapping[Node, InlinedCall] = field(default_factory=dict)
    # The input nodes of the other varyings the result reads (not `input`): held constant by
    # the analyses, passed by value to the explicit-footprint entry (docs/frontend.md).
    held: tuple[Node, ...] = ()

    def with_result(self, result: Node) -> Program:
        return replace(self, result=result)
