"""The front end's pipeline: read, preprocess, parse, find the entry, validate, lower."""

from __future__ import annotations

import os

from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl.entry import find_entry
from bandlimit.front.glsl.parse import parse_tree, span_of, syntax_errors
from bandlimit.front.glsl.preprocess import preprocess
from bandlimit.front.glsl.source import check_text, read_source
from bandlimit.front.glsl.unit import ShaderLowerer
from bandlimit.front.glsl.validate import refine_syntax_errors, validate_user_source
from bandlimit.ir import Program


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
    return ShaderLowerer(pp, tree.root_node, ent).lower(pp.version, dialect)


def load_shader(path: str | os.PathLike[str], entry: str | None = None) -> Program:
    """Read and lower the shader file at `path` (size, encoding and content are checked)."""
    source = read_source(path)
    return parse_shader(source.text, str(path), entry)
