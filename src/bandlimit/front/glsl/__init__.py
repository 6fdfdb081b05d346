"""The GLSL front end: tree-sitter parsing, glslang validation, lowering to the IR.

`parse_shader(text)` / `load_shader(path)` return a `bandlimit.ir.Program`; anything bad or
unsupported raises `BandlimitError` with file:line:col diagnostics. `wrap_user_source` turns
user source into a complete fragment shader (for glslang and for rendering the original).
See docs/frontend.md for what is supported.
"""

from bandlimit.front.glsl.shader import load_shader, parse_shader
from bandlimit.front.glsl.source import MAX_SOURCE_BYTES
from bandlimit.front.glsl.validate import wrap_user_source

__all__ = ["MAX_SOURCE_BYTES", "load_shader", "parse_shader", "wrap_user_source"]
