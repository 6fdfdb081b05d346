"""What `bandlimit check` reports of a lowered shader, and its round trip through the IR.

It sits beside `compiler`: counting candidate sites reads the analysis and the IR, and the
round trip is the back end's; the CLI prints the summary and never reaches below this layer.
"""

from __future__ import annotations

from dataclasses import dataclass

from bandlimit.analysis.candidates import count_table1_sites
from bandlimit.back.glsl import EmitOptions, Target, emit_program
from bandlimit.ir import Program, topological


@dataclass(frozen=True)
class ShaderSummary:
    entry: str  # "kind name -> type"
    functions: tuple[str, ...]
    uniforms: tuple[str, ...]
    ir_nodes: int
    candidate_sites: int  # the paper's Table 1 sites


def summarize(program: Program) -> ShaderSummary:
    e = program.entry
    return ShaderSummary(f"{e.kind} {e.name} -> {e.result_type}", tuple(program.functions),
                         tuple(u.name for u in program.uniforms), len(topological(program.result)),
                         count_table1_sites(program.result, program.input))


def round_trip(program: Program, target: Target = "glsl330") -> str:
    """The shader re-emitted from its IR (what `check --emit` writes)."""
    return emit_program(program, EmitOptions(target=target))
