"""Value structure: what each node's values are under the pixel kernel, beyond its slope.

A side table propagated bottom-up like the variance model (DESIGN §8, "Know what a value is"):

- `UNIFORM`: constant over the image — it does not vary, or provably so (`0.0 * p.y`);
- `INTEGER`: integer-valued everywhere (`floor ceil round trunc step sign`, comparisons, int
  casts, sums and products of integers and integer constants, `mod`/`abs`/`min`/`max` of
  integers, selects between integers);
- `PIECEWISE`: piecewise constant — a function of uniform and integer-valued values only (cell
  ids scaled, per-cell hashes, lookups), or a select between such values;
- `PLATEAU`: bounded with plateaus of positive probability (`clamp`, `saturate`, `min`/`max`
  with a uniform bound, `smoothstep` with uniform edges, and affine maps of those by uniforms);
- `GENERAL`: anything else (affine inputs, smooth functions, patterns).

A discontinuous built-in whose argument is piecewise constant never crosses the jumps its
envelope's slope would smooth across: its band-limited value comes from the argument's own
discrete distribution, or it is left alone (`rewrite/sites.py`, `rewrite/discrete.py`).

Hashes are data (the structural recogniser here, whatever the constants): a *hash output* is a
varying, piecewise-constant value made by scrambling piecewise-constant inputs — a rounding or
`fract`/`mod` of a non-integer piecewise value (`fract(cell * 0.1031)`, `mod289`'s
`floor(x / 289)`, `fract(sin(dot(c, k)) * 43758.5453)`), or `mod` of a nonlinear integer
polynomial by a large constant (`permute`'s `mod((34x + 1)·x, 289)`) — plus the
hashes `lattice.py` knows (big multipliers, integer casts, table lookups). Whatever feeds a hash
(`hashed`) is never smoothed, and the cell ids (`cells`: the roundings of a non-piecewise value
that feed a hash) have slope 0 in the footprint.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from enum import IntEnum

from bandlimit.analysis.lattice import cell_indices, hash_input, hash_nodes, hashed_nodes
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op

Dependence = Mapping[Node, frozenset[int]]


class Structure(IntEnum):
    """Ordered so that the join of UNIFORM < INTEGER < PIECEWISE < GENERAL is their max;
    PLATEAU joins with anything but a uniform to GENERAL."""

    UNIFORM = 0
    INTEGER = 1
    PIECEWISE = 2
    PLATEAU = 3
    GENERAL = 4


ROUNDINGS = frozenset({"floor", "ceil", "round", "roundEven", "trunc"})
INTEGER_CALLS = ROUNDINGS | {"step", "sign"}
# discontinuous built-ins: their envelope's slope is wrong on a piecewise-constant argument
DISCONTINUOUS = ROUNDINGS | {"fract", "mod", "step", "sign"}
_INTEGER_PRESERVING = frozenset({"abs", "min", "max", "clamp"})
_PLATEAU_CALLS = frozenset({"clamp", "min", "max"})
_AFFINE = frozenset({Op.ADD, Op.SUB, Op.NEG, Op.MUL, Op.DIV, Op.SWIZZLE})


@dataclass(frozen=True)
class ValueStructure:
    """The structure of every node under a root, and the hashes among them."""

    kinds: Mapping[Node, Structure]
    hashes: frozenset[Node]  # structural hash outputs
    hashed: frozenset[Node]  # every varying node whose value flows into a hash
    cells: frozenset[Node]  # cell ids: roundings of a non-piecewise value that feed a hash
    # white noise: hash outputs of a continuous argument (no cell id), feeding no other hash
    white: frozenset[Node] = frozenset()

    def of(self, n: Node) -> Structure:
        """A node's structure; one built over the table's nodes (a site's `x − edge`) is
        derived from theirs."""
        known = self.kinds.get(n)
        if known is not None:
            return known
        if n.op == Op.CONST:
            return Structure.UNIFORM
        if n.args and all(a in self.kinds for a in n.args):
            varies = any(self.kinds[a] != Structure.UNIFORM for a in n.args)
            return _kind(n, self.kinds, varies)
        return Structure.GENERAL

    def piecewise(self, n: Node) -> bool:
        """Constant over each cell of some partition of the image (uniform values included)."""
        return self.of(n) <= Structure.PIECEWISE

    def integer(self, n: Node) -> bool:
        return self.of(n) == Structure.INTEGER

    def zero_slope(self) -> frozenset[Node]:
        """What the footprint holds constant: cell ids and hash outputs."""
        return self.cells | self.hashes


def _integer_constant(n: Node) -> bool:
    if n.op != Op.CONST or n.type.is_array:
        return False
    return all(isinstance(v, bool) or math.isfinite(float(v)) and float(v) == round(float(v))
               for v in n.attr)


def _zero(n: Node) -> bool:
    return n.op == Op.CONST and not n.type.is_array and all(float(v) == 0.0 for v in n.attr)


def _integral(n: Node, kinds: Mapping[Node, Structure]) -> bool:
    """Integer-valued: an integer-valued varying node or an integer constant."""
    return kinds[n] == Structure.INTEGER or _integer_constant(n)


def _join(parts: list[Structure]) -> Structure:
    top = max(parts, default=Structure.UNIFORM)
    if top == Structure.PLATEAU and any(p != Structure.UNIFORM for p in parts if p != top):
        return Structure.GENERAL
    return top


def _plateau(n: Node, kinds: Mapping[Node, Structure]) -> bool:
    """clamp/min/max of one varying value with uniform bounds, or an affine map of a plateau
    by uniforms (the varying part is neither piecewise nor general's join: checked first)."""
    args = [kinds[a] for a in n.args]
    varying = [a for a in args if a != Structure.UNIFORM]
    if n.op == Op.CALL and n.attr in _PLATEAU_CALLS and len(n.args) >= 2:
        return len(varying) == 1 and (n.attr != "clamp" or args[0] != Structure.UNIFORM)
    if n.op == Op.CALL and n.attr == "smoothstep":  # rests on 0 and 1 outside its edges
        return varying == [args[2]]
    if n.op in _AFFINE and varying == [Structure.PLATEAU]:
        return n.op != Op.DIV or args[-1] == Structure.UNIFORM
    return False


def _kind(n: Node, kinds: Mapping[Node, Structure], varies: bool) -> Structure:
    """One node's structure from its arguments'."""
    if not varies or n.op == Op.CONST:
        return Structure.UNIFORM
    if n.op == Op.INPUT or n.op == Op.UNIFORM:
        return Structure.GENERAL
    if (n.op == Op.MUL and any(_zero(a) for a in n.args)
            or n.op in (Op.SUB, Op.CALL) and len(n.args) == 2 and n.args[0] is n.args[1]
            and (n.op == Op.SUB or n.attr == "step")):
        return Structure.UNIFORM  # 0·x, x − x, step(x, x): varying by dependence, not in value
    if n.type.scalar in ("int", "uint", "bool") or n.op == Op.CALL and n.attr in INTEGER_CALLS:
        return Structure.INTEGER
    if n.op == Op.SELECT:
        values = n.args[1:]
        if all(_integral(a, kinds) for a in values):
            return Structure.INTEGER
        if all(kinds[a] <= Structure.PIECEWISE for a in values):
            return Structure.PIECEWISE
    elif _keeps_integers(n) and all(_integral(a, kinds) for a in n.args):
        return Structure.INTEGER
    joined = _join([kinds[a] for a in n.args])
    if joined <= Structure.PIECEWISE:
        return Structure.UNIFORM if joined == Structure.UNIFORM else Structure.PIECEWISE
    return Structure.PLATEAU if _plateau(n, kinds) else Structure.GENERAL


def _keeps_integers(n: Node) -> bool:
    """Ops whose value is an integer when every argument is one."""
    if n.op in (Op.ADD, Op.SUB, Op.NEG, Op.MUL, Op.SWIZZLE, Op.CONSTRUCT):
        return not (n.op == Op.MUL and n.type.is_matrix)
    if n.op == Op.INDEX:
        return True
    if n.op == Op.CALL and n.attr in _INTEGER_PRESERVING:
        return True
    return n.op == Op.CALL and n.attr == "mod" and _integer_constant(n.args[1])


HASH_MODULUS = 16.0  # |M| from which `mod(P(i), M)` of a nonlinear integer polynomial scrambles


def _degree(n: Node, kinds: Mapping[Node, Structure], memo: dict[Node, int]) -> int:
    """The polynomial degree of a node in its varying leaves (any non-polynomial op is one)."""
    known = memo.get(n)
    if known is not None:
        return known
    if kinds[n] == Structure.UNIFORM:
        degree = 0
    elif n.op == Op.MUL:
        degree = sum(_degree(a, kinds, memo) for a in n.args)
    elif n.op in (Op.ADD, Op.SUB, Op.NEG, Op.SWIZZLE, Op.CONSTRUCT):
        degree = max(_degree(a, kinds, memo) for a in n.args)
    else:
        degree = 1
    memo[n] = degree
    return degree


def _polynomial_hash(n: Node, kinds: Mapping[Node, Structure], memo: dict[Node, int]) -> bool:
    """`mod(P(i), M)`: simplex and Perlin noise's `permute`, `mod((34i + 1)·i, 289)`. An integer
    polynomial mod M is periodic in each argument with a period dividing M, so a linear one
    (`mod(i + j, 2)`, a checker) or a small M (`mod(i², 2) = mod(i, 2)`, a parity) is a pattern
    the discrete rules do exactly; a nonlinear one mod a large M is a per-cell random value."""
    if n.attr != "mod" or len(n.args) != 2 or kinds[n.args[0]] != Structure.INTEGER:
        return False
    modulus = n.args[1]
    return (modulus.op == Op.CONST and not modulus.type.is_array
            and all(abs(float(v)) >= HASH_MODULUS for v in modulus.attr)
            and _degree(n.args[0], kinds, memo) >= 2)


def _is_hash(n: Node, kinds: Mapping[Node, Structure], memo: dict[Node, int]) -> bool:
    """A scrambling of piecewise-constant values: a rounding or fract/mod of a non-integer
    piecewise value, or a nonlinear integer polynomial mod a large constant (`memo`: the
    polynomial degrees seen). (`sin`/`cos` of a cell id alone is not one:
    `0.5 + 0.5·cos(id + c)`, a colour per cell, is smooth in the id, and the envelope smooths
    it well.)"""
    if n.op != Op.CALL or not n.args or kinds[n] == Structure.UNIFORM:
        return False
    return ((n.attr in ROUNDINGS or n.attr in ("fract", "mod"))
            and kinds[n.args[0]] == Structure.PIECEWISE or _polynomial_hash(n, kinds, memo))


def _closure_below(order: list[Node], roots: set[Node]) -> set[Node]:
    """Every node reachable from the arguments of `roots` (users before arguments)."""
    below: set[Node] = set()
    for n in reversed(order):
        if n in below or n in roots:
            below.update(n.args)
    return below


def value_structure(root: Node, dependence: Dependence) -> ValueStructure:
    """The structure of every node under `root`; `dependence` is `input_dependence`'s."""
    order = topological(root)
    kinds: dict[Node, Structure] = {}
    for n in order:
        kinds[n] = _kind(n, kinds, bool(dependence.get(n, frozenset({0}))))
    degrees: dict[Node, int] = {}
    hashes = {n for n in order if _is_hash(n, kinds, degrees)} | set(hash_nodes(root))
    white = _white_noises(hashes, kinds, hashed_nodes(root))
    hashes -= white
    hashed = (_closure_below(order, hashes) | set(hashed_nodes(root))) - {
        n for n in order if kinds[n] == Structure.UNIFORM}
    cells = {n for n in hashed if n.op == Op.CALL and n.attr in ROUNDINGS
             and kinds[n.args[0]] > Structure.PIECEWISE} | set(cell_indices(root))
    return ValueStructure(kinds, frozenset(hashes), frozenset(hashed), frozenset(cells),
                          frozenset(white))


def _white_noises(hashes: set[Node], kinds: Mapping[Node, Structure],
                  hashed: frozenset[Node]) -> set[Node]:
    """The hash outputs `fract(x·c)` whose varying `x` is a continuous function of the input
    (`fract(sin(dot(p, k)) · 43758.5453)` of the position itself: no rounding, `fract`, `mod`
    or `step` under it, so no cell id, however spelled — `uv − mod(uv, r)` is one) and that feed
    no other hash: white noise, not a per-cell value. Its Gaussian average is the general
    `fract` rule's over `x·c`, whose footprint spans thousands of periods at any ordinary
    scale: the noise's mean, ½ (docs/builtins.md, "White noise"); left alone it is aliased at
    every pixel."""
    out = set()
    for n in hashes:
        x = hash_input(n)
        if (x is not None and n.attr == "fract" and n not in hashed
                and kinds.get(x, Structure.UNIFORM) != Structure.UNIFORM
                and not any(m.op == Op.CALL and m.attr in DISCONTINUOUS
                            for m in topological(x))):
            out.add(n)
    return out
