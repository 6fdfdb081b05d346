"""Seeded mutated shader files for the CLI fuzz target (issue 17): `mutant(seed)`.

A mutant starts from a corpus shader (`tests/corpus/realworld/` and the built-ins) and takes
one to three mutations, each a small named function of a `random.Random` and the text:

- structural, on tokens and lines: delete, duplicate or swap a token or a line, change a
  number to a huge, tiny, negative or NaN-producing value, nest an operand in parentheses,
  calls or a long sum, insert a preprocessor line, swap an identifier for another, truncate;
- bytes: flip or insert random bytes, invalid UTF-8, NUL, CRLF or lone CR line ends, a
  byte-order mark, control and bidirectional characters.

The same seed gives the same bytes in every process (`random.Random(seed)` over sorted files).
The file name a mutant is written under is sometimes odd too (spaces, brackets, colons,
non-ASCII), since paths are echoed in every message.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from pathlib import Path

_SRC = Path(__file__).resolve().parents[1]
CORPUS_DIRS = (_SRC.parents[1] / "tests" / "corpus" / "realworld", _SRC / "shaders")

# identifiers, numbers (with exponents and suffixes), comments, operators, whitespace
_TOKEN = re.compile(r"[A-Za-z_]\w*|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[uUfF]?|//[^\n]*"
                    r"|/\*.*?\*/|[-+*/%<>=!&|^]=?|&&|\|\||\+\+|--|<<|>>|\s+|.", re.DOTALL)
_NUMBER = re.compile(r"(?<![\w.])(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?(?![\w.])")
_IDENT = re.compile(r"\b[A-Za-z_]\w*\b")

NUMBERS = ("1e38", "1e39", "3.4028235e38", "1e308", "1e-45", "1e-400", "0.0", "-0.0", "-1.0",
           "-1", "0", "1e10", "99999999999", "2147483647", "2147483648", "-2147483649",
           "4294967296", "0xFFFFFFFF", "0x1FFFFFFFF", "1000000", "100000", "65536", "007",
           "1.", ".5", "(0.0/0.0)", "(1.0/0.0)", "(-1.0/0.0)", "sqrt(-1.0)", "log(0.0)",
           "1e", "1.0e+", "0x", "1.0f", "5u", "-2147483648")
DIRECTIVES = ("#define X", "#define fract(x) x", "#define float int", "#define vec3 vec2",
              "#undef PI", "#if 0", "#if 1", "#else", "#endif", "#elif 1", "#ifdef GL_ES",
              "#ifndef X", "#version 300 es", "#version 330", "#version 999", "#version",
              "#line 0", "#line 99999999", "#line -1", "#line 5 7", "#pragma optimize(off)",
              "#extension GL_OES_standard_derivatives : enable", "#extension all : require",
              "#error boom", "#define A(x) A(x)", "#define M M M", "#define F(a,b) a##b",
              '#include "other.glsl"', "#if 1/0", "#if (", "#if defined(", "#", "##", "#define",
              "#define S(x) #x", "#if 99999999999999999999", "#define __LINE__ 1")
WRAPPERS = ("(", "fract(", "sin(", "-(", "vec2(", "abs(", "floor(", "step(0.5, ")
KEYWORDS = ("float", "int", "vec2", "vec3", "vec4", "mat2", "bool", "void", "return", "if",
            "else", "for", "while", "do", "break", "continue", "discard", "const", "uniform",
            "in", "out", "inout", "struct", "true", "false", "precision", "highp", "sampler2D",
            "main", "shade", "mainImage", "gl_FragCoord", "gl_FragColor", "texture", "switch")
SPECIAL_TEXT = ("\u00e9", "\u200b", "\u202e", "\U0001f600", "\u00a0", "\t", "\f", "\v", "\x1b[31m",
                "\x7f", "\\", "\\\n", "@", "$", "`", "'", '"', "[/x]", ":x:", "\ufeff")
BAD_BYTES = (b"\xff", b"\xfe\xff", b"\xc3\x28", b"\xed\xa0\x80", b"\xc0\xaf", b"\xe2\x82",
             b"\xf4\x90\x80\x80", b"\x80", b"\x00", b"\x00\x00\x00", b"\xef\xbb\xbf")
ODD_NAMES = ("a b.glsl", "[x].glsl", "[/x].glsl", "[bold]x.glsl", ":x:.glsl", "\u00fcn\u00ef.glsl",
             "-x.glsl", "x.frag", "no_suffix", "x.glsl.glsl", "%s%n.glsl", "x;y.glsl",
             "<!--<script>.glsl", "x\u202e.glsl")


@dataclass(frozen=True)
class Mutant:
    seed: int
    base: str  # the corpus file it came from
    ops: tuple[str, ...]  # the mutations applied, in order
    data: bytes
    name: str  # the file name to write it under

    def describe(self) -> str:
        return f"seed {self.seed}: {self.base} + {', '.join(self.ops) or 'nothing'}"


@cache
def corpus() -> tuple[tuple[str, str], ...]:
    """(name, text) of every corpus shader, in a fixed order."""
    files = sorted(p for d in CORPUS_DIRS if d.is_dir() for p in d.rglob("*.glsl"))
    return tuple((str(p.relative_to(_SRC.parents[1])), p.read_text(encoding="utf-8"))
                 for p in files)


def tokens(text: str) -> list[str]:
    return _TOKEN.findall(text)


def _solid(toks: list[str]) -> list[int]:
    """Indices of the tokens that are not whitespace."""
    return [i for i, t in enumerate(toks) if not t.isspace()] or [0]


# -- structural mutations (text in, text out) ------------------------------------------------

def delete_token(rng: random.Random, text: str) -> str:
    toks = tokens(text)
    i = rng.choice(_solid(toks))
    return "".join(toks[:i] + toks[i + 1:])


def duplicate_token(rng: random.Random, text: str) -> str:
    toks = tokens(text)
    i = rng.choice(_solid(toks))
    return "".join(toks[:i + 1] + toks[i:])


def swap_tokens(rng: random.Random, text: str) -> str:
    toks = tokens(text)
    i, j = rng.choice(_solid(toks)), rng.choice(_solid(toks))
    toks[i], toks[j] = toks[j], toks[i]
    return "".join(toks)


def insert_token(rng: random.Random, text: str) -> str:
    toks = tokens(text)
    i = rng.randrange(len(toks) + 1)
    new = rng.choice(KEYWORDS + tuple(t for t in toks if not t.isspace()))
    return "".join(toks[:i] + [" ", new, " "] + toks[i:])


def _lines(text: str) -> list[str]:
    return text.split("\n")


def delete_line(rng: random.Random, text: str) -> str:
    lines = _lines(text)
    del lines[rng.randrange(len(lines))]
    return "\n".join(lines)


def duplicate_line(rng: random.Random, text: str) -> str:
    lines = _lines(text)
    i = rng.randrange(len(lines))
    return "\n".join(lines[:i + 1] + lines[i:i + 1] * rng.choice((1, 2, 50)) + lines[i + 1:])


def swap_lines(rng: random.Random, text: str) -> str:
    lines = _lines(text)
    i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
    lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines)


def change_number(rng: random.Random, text: str) -> str:
    found = list(_NUMBER.finditer(text))
    if not found:
        return insert_token(rng, text)
    m = rng.choice(found)
    return text[:m.start()] + rng.choice(NUMBERS) + text[m.end():]


def nest(rng: random.Random, text: str) -> str:
    """Wrap an operand (a number or identifier) in k parentheses, calls or a long sum."""
    found = list(_NUMBER.finditer(text)) or list(_IDENT.finditer(text))
    if not found:
        return text
    m = rng.choice(found)
    k = rng.choice((2, 10, 100, 300, 1000, 3000))
    if rng.random() < 0.3:  # a long flat sum: real generated shaders are long
        inner = "(" + " + ".join([m.group()] * k) + ")"
    else:
        opener = rng.choice(WRAPPERS)
        inner = opener * k + m.group() + ")" * k
    return text[:m.start()] + inner + text[m.end():]


def insert_directive(rng: random.Random, text: str) -> str:
    lines = _lines(text)
    if rng.random() < 0.1:  # a small macro bomb: 2^levels tokens
        levels = rng.choice((4, 8, 12, 16))
        new = ["#define A0 1.0"] + [f"#define A{i} (A{i - 1}+A{i - 1})" for i in range(1, levels)]
        new.append(f"float bomb_() {{ return A{levels - 1}; }}")
    else:
        new = [rng.choice(DIRECTIVES)]
    i = rng.randrange(len(lines) + 1)
    return "\n".join(lines[:i] + new + lines[i:])


def rename(rng: random.Random, text: str) -> str:
    """Replace every use of one identifier by another (or a keyword)."""
    names = sorted(set(_IDENT.findall(text)))
    if not names:
        return text
    old = rng.choice(names)
    new = rng.choice(names + list(KEYWORDS))
    return re.sub(rf"\b{re.escape(old)}\b", new, text)


def insert_text(rng: random.Random, text: str) -> str:
    i = rng.randrange(len(text) + 1)
    return text[:i] + rng.choice(SPECIAL_TEXT) + text[i:]


def truncate(rng: random.Random, text: str) -> str:
    return text[:rng.randrange(len(text) + 1)]


TEXT_MUTATIONS: dict[str, Callable[[random.Random, str], str]] = {
    f.__name__: f for f in (delete_token, duplicate_token, swap_tokens, insert_token,
                            delete_line, duplicate_line, swap_lines, change_number, nest,
                            insert_directive, rename, insert_text, truncate)}


# -- byte mutations (bytes in, bytes out) ----------------------------------------------------

def flip_bytes(rng: random.Random, data: bytes) -> bytes:
    out = bytearray(data)
    for _ in range(rng.choice((1, 2, 8))):
        if out:
            out[rng.randrange(len(out))] = rng.randrange(256)
    return bytes(out)


def insert_bytes(rng: random.Random, data: bytes) -> bytes:
    i = rng.randrange(len(data) + 1)
    new = rng.choice(BAD_BYTES) if rng.random() < 0.7 else rng.randbytes(rng.choice((1, 4, 64)))
    return data[:i] + new + data[i:]


def line_ends(rng: random.Random, data: bytes) -> bytes:
    """CRLF everywhere, lone CRs, or mixed."""
    choice = rng.randrange(3)
    if choice == 0:
        return data.replace(b"\n", b"\r\n")
    if choice == 1:
        return data.replace(b"\n", b"\r")
    lines = data.split(b"\n")
    return b"".join(line + rng.choice((b"\n", b"\r\n", b"\r", b"\n\r")) for line in lines)


def byte_order_mark(rng: random.Random, data: bytes) -> bytes:
    boms = (b"\xef\xbb\xbf", b"\xff\xfe", b"\xfe\xff", b"\xef\xbb\xbf\xef\xbb\xbf")
    return rng.choice(boms) + data


BYTE_MUTATIONS: dict[str, Callable[[random.Random, bytes], bytes]] = {
    f.__name__: f for f in (flip_bytes, insert_bytes, line_ends, byte_order_mark)}


def mutate(rng: random.Random, text: str, count: int) -> tuple[tuple[str, ...], bytes]:
    """Apply `count` mutations (text ones first, byte ones last); their names and the bytes."""
    names = sorted(TEXT_MUTATIONS) + sorted(BYTE_MUTATIONS)
    # structural mutations are three times as likely as byte edits
    weights = [3.0] * len(TEXT_MUTATIONS) + [1.0] * len(BYTE_MUTATIONS)
    chosen = rng.choices(names, weights, k=count)
    chosen.sort(key=lambda n: n in BYTE_MUTATIONS)
    for name in chosen:
        if name in TEXT_MUTATIONS:
            text = TEXT_MUTATIONS[name](rng, text)
    data = text.encode("utf-8")
    for name in chosen:
        if name in BYTE_MUTATIONS:
            data = BYTE_MUTATIONS[name](rng, data)
    return tuple(chosen), data


def mutant(seed: int) -> Mutant:
    """The mutated shader of `seed`: a corpus file and one to three mutations."""
    rng = random.Random(seed)
    base, text = rng.choice(corpus())
    ops, data = mutate(rng, text, rng.choice((1, 1, 2, 3)))
    name = rng.choice(ODD_NAMES) if rng.random() < 0.05 else "shader.glsl"
    return Mutant(seed, base, ops, data, name)
