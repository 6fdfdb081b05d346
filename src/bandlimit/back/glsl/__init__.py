"""The GLSL back end: IR → GLSL 3.30 core or GLSL ES 3.00 text.

`emit_program` writes a whole `Program` in its entry-point form (or as `shade(vec2 p)`);
`emit_function` / `emit_body` write any DAG as a function body, for the band-limiting
compiler's `shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)`; `Namer` hands out clash-free names.
"""

from bandlimit.back.glsl.emit import Body, declaration, emit_body, emit_function
from bandlimit.back.glsl.expressions import Expr, float_text, literal
from bandlimit.back.glsl.keywords import is_reserved
from bandlimit.back.glsl.namer import Namer
from bandlimit.back.glsl.program import EmitOptions, Target, as_vec4, emit_program, version_header
from bandlimit.back.glsl.validate import emitted_errors, standalone

__all__ = [
    "Body", "EmitOptions", "Expr", "Namer", "Target", "as_vec4", "declaration", "emit_body",
    "emit_function", "emit_program", "emitted_errors", "float_text", "is_reserved", "literal",
    "standalone", "version_header",
]
