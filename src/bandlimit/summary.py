"""What `bandlimit check` reports of a lowered shader, and its round trip through the IR.

It sits beside `compiler`: the candidate sites are the ones `compile` considers (the
compiler's own analyses under its default options, so that `check` and `compile` never
disagree), and the round trip is the back end's; the CLI prints the summary and never reaches
below this layer.
"""

from __future__ import annotations

from dataclasses import dataclass

from bandlimit.back.glsl import EmitOptions, Target, emit_program
from bandlimit.compiler import analyses_of
from bandlimit.ir import Program, topological
from bandlimit.rewrite.options import RewriteOptions


@dataclass(frozen=True)
class ShaderSummary:
    entry: str  # "kind name -> type"
    functions: tuple[str, ...]
    uniforms: tuple[str, ...]
    ir_nodes: int
    candidate_sites: int  # the sites `compile` considers under its default options


def summarize(program: Program, options: RewriteOptions = RewriteOptions()) -> ShaderSummary:
    """The summary `check` prints; its site count is `compile`'s under the same `options`."""
    e = program.entry
    return ShaderSummary(f"{e.kind} {e.name} -> {e.result_type}", tuple(program.functions),
                         tuple(u.name for u in program.uniforms), len(topological(program.result)),
                         len(analyses_of(program, options).sites))


def round_trip(program: Program, target: Target = "glsl330") -> str:
    """The shader re-emitted from its IR (what `check --emit` writes)."""
    return emit_program(program, EmitOptions(target=target))
