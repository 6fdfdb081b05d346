"""Polynomials of one `fract`: which original nodes are `Σ c_k·fract(u)^k` (k ≤ 4), a side table.

The variance model (`moments.py`) reads it: such a node has an exact kernel mean
`Σ c_k E[fract(X)^k]`, and of degree ≤ 2 an exact variance. A node is one when it is a `fract`
call site, or a sum, difference, product, constant scale, negation or swizzle of ones over the
same `u` (scalar constant coefficients; a scalar polynomial broadcast against a vector is none).
The table depends on the original DAG and its fract sites only, so it belongs to the analyses
(`analyses.py`); it is filled on demand, since the rewrite also asks about nodes built over
original ones (a step's `x − edge`).
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.node import unvisited
from bandlimit.ir.ops import Op

MAX_DEGREE = 4  # E[fract^k] for k ≤ 4: the components of bl_fract_moments


@dataclass(frozen=True)
class Poly:
    """`Σ coeffs[k]·fract(source)^k`, componentwise, with scalar constant coefficients."""

    source: Node  # the original argument u of fract(u)
    coeffs: tuple[float, ...]

    @property
    def degree(self) -> int:
        return len(self.coeffs) - 1

    def plus(self, other: Poly, sign: float = 1.0) -> Poly:
        n = max(len(self.coeffs), len(other.coeffs))
        a, b = (_padded(p.coeffs, n) for p in (self, other))
        return Poly(self.source, _trimmed(tuple(x + sign * y for x, y in zip(a, b, strict=True))))

    def times(self, other: Poly) -> Poly:
        out = [0.0] * (self.degree + other.degree + 1)
        for i, x in enumerate(self.coeffs):
            for j, y in enumerate(other.coeffs):
                out[i + j] += x * y
        return Poly(self.source, _trimmed(tuple(out)))

    def scaled(self, c: float) -> Poly:
        return Poly(self.source, tuple(c * x for x in self.coeffs))

    def shifted(self, c: float) -> Poly:
        return self.plus(Poly(self.source, (c,)))


def _padded(coeffs: tuple[float, ...], n: int) -> tuple[float, ...]:
    return coeffs + (0.0,) * (n - len(coeffs))


def _trimmed(coeffs: tuple[float, ...]) -> tuple[float, ...]:
    while len(coeffs) > 1 and coeffs[-1] == 0.0:
        coeffs = coeffs[:-1]
    return coeffs


class FractPolynomials:
    """`poly(n)`: node `n` as a polynomial of one fract site's value, or None (memoized)."""

    def __init__(self, fract_sites: Collection[Node]) -> None:
        self.fract_sites = frozenset(fract_sites)
        self._found: dict[Node, Poly | None] = {}

    def __bool__(self) -> bool:
        return bool(self.fract_sites)

    def poly(self, n: Node) -> Poly | None:
        if n not in self._found:
            # arguments first, so `_poly_of` finds them memoized: no recursion down a long sum
            for m in unvisited(n, self._found):
                self._found[m] = self._poly_of(m)
        return self._found[n]

    def _poly_of(self, n: Node) -> Poly | None:
        if n.type.scalar != "float" or n.type.is_array or n.type.is_matrix:
            return None
        if n.op == Op.CALL and n.attr == "fract":
            return Poly(n.args[0], (0.0, 1.0)) if n in self.fract_sites else None
        if n.op == Op.SWIZZLE:
            inner = self.poly(n.args[0])
            if inner is None:
                return self._picked(n)
            return Poly(ir.swizzle(inner.source, n.attr), inner.coeffs)
        if n.op == Op.NEG:
            inner = self.poly(n.args[0])
            return None if inner is None else inner.scaled(-1.0)
        if n.op in (Op.ADD, Op.SUB, Op.MUL, Op.DIV) and len(n.args) == 2:
            return self._binary(n)
        return None

    def _picked(self, n: Node) -> Poly | None:
        """A swizzle of a componentwise sum, product or negation, as that operation of the
        swizzled arguments: a component of `fract(p) + vec2(0.0, 0.05)` is a polynomial of
        `fract(p.y)` although the vector (a non-splat constant) is none."""
        a = n.args[0]
        if a.op not in (Op.ADD, Op.SUB, Op.MUL, Op.DIV, Op.NEG) or not a.type.is_vector \
                or any(x.type != a.type and x.type != ir.FLOAT for x in a.args):
            return None
        parts = tuple(x if x.type == ir.FLOAT else ir.swizzle(x, n.attr) for x in a.args)
        return self.poly(Node(a.op, n.type, parts, a.attr))

    def _binary(self, n: Node) -> Poly | None:
        found = self._combined(n)
        # a scalar polynomial broadcast against a vector is no polynomial of the vector's source
        return found if found is not None and found.source.type == n.type else None

    def _combined(self, n: Node) -> Poly | None:
        a, b = n.args
        pa, pb = self.poly(a), self.poly(b)
        ca, cb = ir.splat_value(a), ir.splat_value(b)
        if n.op == Op.DIV:
            return pa.scaled(1.0 / cb) if pa is not None and cb not in (None, 0.0) else None
        if pa is not None and pb is not None:
            if pa.source != pb.source:
                return None
            if n.op == Op.MUL:
                return pa.times(pb) if pa.degree + pb.degree <= MAX_DEGREE else None
            return pa.plus(pb, 1.0 if n.op == Op.ADD else -1.0)
        poly, const = (pa, cb) if pa is not None else (pb, ca)
        if poly is None or const is None:
            return None
        if n.op == Op.MUL:
            return poly.scaled(const)
        if n.op == Op.ADD:
            return poly.shifted(const)
        # a − b with one constant side: p − c, or c − p
        return poly.shifted(-const) if pa is not None else poly.scaled(-1.0).shifted(const)
