"""tree-sitter parsing of preprocessed GLSL, and syntax errors as diagnostics."""

from __future__ import annotations

import warnings
from collections.abc import Iterator

import tree_sitter
import tree_sitter_glsl_spec

from bandlimit.diagnostics import Diagnostic, Span
from bandlimit.front.glsl.preprocess import Preprocessed

with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)  # the grammar hands out a raw pointer
    LANGUAGE = tree_sitter.Language(tree_sitter_glsl_spec.language())
_PARSER = tree_sitter.Parser(LANGUAGE)

TSNode = tree_sitter.Node

SYNTAX_HINT = ("check the statement just before this point; the front end accepts GLSL 330 / "
               "GLSL ES fragment shaders (functions, structs, const arrays, uniforms)")


def parse_tree(pp: Preprocessed) -> tree_sitter.Tree:
    return _PARSER.parse(pp.text.encode("ascii"))


def span_of(pp: Preprocessed, node: TSNode) -> Span:
    return pp.span(node.start_byte, max(node.end_byte, node.start_byte + 1))


def _bad_nodes(node: TSNode) -> Iterator[TSNode]:
    """ERROR and MISSING nodes in source order (a loop: a long `a + b + ...` is a deep tree)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if n.is_missing or n.type == "ERROR":
            yield n
        elif n.has_error:
            stack.extend(reversed(n.children))


def _first_token(node: TSNode) -> TSNode:
    while node.child_count:
        node = node.children[0]
    return node


def syntax_errors(pp: Preprocessed, tree: tree_sitter.Tree) -> list[Diagnostic]:
    """One diagnostic per ERROR or MISSING node (the first few), at its first token."""
    out: list[Diagnostic] = []
    for bad in _bad_nodes(tree.root_node):
        if bad.is_missing:
            what = bad.type if not bad.is_named else bad.type.replace("_", " ")
            span = pp.span(bad.start_byte, bad.start_byte + 1)
            out.append(Diagnostic(f"syntax error: expected '{what}'", span, SYNTAX_HINT))
        else:
            tok = _first_token(bad)
            text = tok.text.decode("ascii", "replace") if tok.text else ""
            if tok.start_byte >= len(pp.text.rstrip()):
                out.append(Diagnostic("syntax error: unexpected end of file",
                                      span_of(pp, bad), SYNTAX_HINT))
            else:
                out.append(Diagnostic(f"syntax error: unexpected '{text}'", span_of(pp, tok),
                                      SYNTAX_HINT))
        if len(out) >= 3:
            break
    return out
