"""The front end's pipeline: read, preprocess, parse, find the entry, validate, lower."""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator

from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.front.glsl.entry import find_entry
from bandlimit.front.glsl.parse import parse_tree, span_of, syntax_errors
from bandlimit.front.glsl.preprocess import preprocess
from bandlimit.front.glsl.source import check_text, read_source
from bandlimit.front.glsl.typenames import MAX_NESTING
from bandlimit.front.glsl.unit import ShaderLowerer
from bandlimit.front.glsl.validate import refine_syntax_errors, validate_user_source
from bandlimit.ir import Program

# The lowering recurses once per level of syntactic nesting, a few Python frames each (about
# 7 for a call inside a call), and stops with a diagnostic past `MAX_NESTING` levels (an
# expression, statement or inlined call inside another, counted together); this limit bounds
# the stack that allows, with room for the frames below the lowering. Python's default of 1000
# frames did not suffice (issue 17: RecursionError on large shaders). Since CPython 3.11 (our
# minimum) a Python-to-Python call keeps its frame off the C stack, so the raised limit is
# safe; a RecursionError is still caught, as a last resort, below.
LOWERING_RECURSION_LIMIT = 20 * MAX_NESTING + 10_000


@contextlib.contextmanager
def _deep_recursion(path: str) -> Iterator[None]:
    previous = sys.getrecursionlimit()
    sys.setrecursionlimit(max(previous, LOWERING_RECURSION_LIMIT))
    try:
        yield
    except RecursionError:
        raise BandlimitError([Diagnostic(
            "the shader nests too deeply to compile (expressions, blocks or inlined calls)",
            path=path, hint="split deeply nested expressions or call chains into local variables",
        )]) from None
    finally:
        sys.setrecursionlimit(previous)


def parse_shader(text: str, path: str = "<input>", entry: str | None = None) -> Program:
    """Lower GLSL source `text` to a `Program`; bad input raises `BandlimitError`."""
    source = check_text(text, path)
    pp = preprocess(source)
    tree = parse_tree(pp)
    errors = syntax_errors(pp, tree)
    if errors:
        raise BandlimitError(refine_syntax_errors(pp, errors))
    ent, sig = find_entry(pp, tree.root_node, entry)
    validate_user_source(pp, ent, span_of(pp, sig.name_node))
    dialect = "es300" if pp.version is not None and pp.version.startswith("300") else "glsl330"
    with _deep_recursion(path):
        return ShaderLowerer(pp, tree.root_node, ent).lower(pp.version, dialect)


def load_shader(path: str | os.PathLike[str], entry: str | None = None) -> Program:
    """Read and lower the shader file at `path` (size, encoding and content are checked)."""
    source = read_source(path)
    return parse_shader(source.text, str(path), entry)
