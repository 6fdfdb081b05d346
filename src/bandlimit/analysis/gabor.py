"""Gabor kernels: products `K · exp(−α·dot(d, d)) · cos(k·d + φ)` over a varying vec2 `d`.

Gabor noise (Lagae et al. 2009) is a sum of such kernels around random impulses; the Gaussian
convolution of one kernel is again a Gabor kernel (closed form in `rewrite/closed_forms.py`,
`gabor`), so the sum is band-limited exactly, kernel by kernel. This analysis finds them in the
DAG: a product chain (scalar floats) with exactly one `exp` factor whose argument is
`−α·dot(d, d)` and one `cos` (or `sin`) factor whose argument is affine in the same `d`; every
other factor, α, `k` and `φ` must be constant over a lattice cell (no derivative almost
everywhere: constants, uniforms, anything computed from `floor` or a hash). `d` itself is
typically `q − (cell + jitter)`, whose slope is that of `q`.

Write the kernel so that these factors form one product (e.g. `w * exp(...) * cos(...)`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import bandlimit.ir as ir
from bandlimit.analysis.derivatives import Derivatives
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op


@dataclass(frozen=True)
class GaborKernel:
    node: Node  # the outermost product
    d: Node  # vec2, varying
    alpha: Node  # float: the envelope is exp(−α·|d|²)
    k: Node  # vec2: the cosine's frequency vector
    phase: Node  # float
    factors: tuple[Node, ...]  # the other (cell-constant) factors, K


class _Cell:
    """Constant over a lattice cell: no derivative almost everywhere along either axis."""

    def __init__(self, point: Node) -> None:
        # one direction in which every input component moves: a structurally absent
        # derivative then means no dependence a.e. along any axis
        self.dx = Derivatives({point: ir.const(1.0, point.type)}, envelope=False)

    def constant(self, n: Node) -> bool:
        return n.type.scalar == "float" and self.dx.of(n) is None or n.type.scalar != "float"


def _is_product(n: Node) -> bool:
    return n.op == Op.MUL and n.type == ir.FLOAT and all(a.type == ir.FLOAT for a in n.args)


def _factors(n: Node) -> list[Node]:
    """The factors of a scalar product chain, left to right (a loop: chains can be long)."""
    factors: list[Node] = []
    stack = [n]
    while stack:
        f = stack.pop()
        if _is_product(f):
            stack.extend(reversed(f.args))
        else:
            factors.append(f)
    return factors


def _wave_counts(order: list[Node]) -> dict[Node, tuple[int, int]]:
    """For each scalar product: how many `exp` and how many `cos`/`sin` factors it has (capped
    at 2, enough to tell "exactly one"). Only a (1, 1) product can be a kernel, so the others
    need no factor list (which would make a long product chain quadratic)."""
    counts: dict[Node, tuple[int, int]] = {}
    for n in order:
        if _is_product(n):
            parts = [counts.get(a) or (int(_is_call(a, "exp")), int(_is_call(a, "cos", "sin")))
                     for a in n.args]
            counts[n] = (min(parts[0][0] + parts[1][0], 2), min(parts[0][1] + parts[1][1], 2))
    return counts


def _product(nodes: list[Node]) -> Node:
    out = nodes[0]
    for n in nodes[1:]:
        out = ir.mul(out, n)
    return out


def _is_call(n: Node, *names: str) -> bool:
    return n.op == Op.CALL and n.attr in names and len(n.args) == 1


def _envelope(arg: Node, cell: _Cell) -> tuple[Node, Node] | None:
    """`−α·dot(d, d)` → (d, α)."""
    factors = _factors(arg) if arg.op == Op.MUL else [arg]
    negate = False
    if len(factors) == 1 and arg.op == Op.NEG:
        factors, negate = _factors(arg.args[0]), True
    dots = [f for f in factors if f.op == Op.CALL and f.attr == "dot" and f.args[0] is f.args[1]
            and f.args[0].type == ir.VEC2]
    if len(dots) != 1:
        return None
    rest = [f for f in factors if f is not dots[0]]
    if not all(cell.constant(f) for f in rest) or cell.constant(dots[0].args[0]):
        return None
    scale = _product(rest) if rest else ir.fconst(1.0)
    alpha = scale if negate else ir.neg(scale)
    return dots[0].args[0], alpha


def _affine(e: Node, d: Node, cell: _Cell) -> tuple[Node | None, Node] | None:
    """e = k·d + φ with k, φ constant over the cell → (k or None for 0, φ)."""
    zero = ir.fconst(0.0)
    if e.type != ir.FLOAT:
        return None
    if cell.constant(e):
        return None, e
    if e.op == Op.SWIZZLE and e.args[0] is d and len(e.attr) == 1:
        unit = [0.0, 0.0]
        unit[e.attr[0]] = 1.0
        return ir.const(tuple(unit), ir.VEC2), zero
    if e.op == Op.CALL and e.attr == "dot":
        a, b = e.args
        if a is d and cell.constant(b):
            return b, zero
        if b is d and cell.constant(a):
            return a, zero
        return None
    if e.op == Op.NEG:
        inner = _affine(e.args[0], d, cell)
        if inner is None:
            return None
        k, phi = inner
        return (ir.neg(k) if k is not None else None), ir.neg(phi)
    if e.op in (Op.MUL, Op.DIV):
        a, b = e.args
        if e.op == Op.MUL and cell.constant(a):
            a, b = b, a
        if not cell.constant(b):
            return None
        inner = _affine(a, d, cell)
        if inner is None:
            return None
        k, phi = inner
        op = ir.mul if e.op == Op.MUL else ir.div
        return (op(k, b) if k is not None else None), op(phi, b)
    if e.op in (Op.ADD, Op.SUB):
        first, second = (_affine(a, d, cell) for a in e.args)
        if first is None or second is None:
            return None
        (k1, p1), (k2, p2) = first, second
        if e.op == Op.SUB:
            k2, p2 = (ir.neg(k2) if k2 is not None else None), ir.neg(p2)
        k = k1 if k2 is None else k2 if k1 is None else ir.add(k1, k2)
        return k, ir.add(p1, p2)
    return None


def _kernel(n: Node, cell: _Cell) -> GaborKernel | None:
    factors = _factors(n)
    exps = [f for f in factors if _is_call(f, "exp")]
    waves = [f for f in factors if _is_call(f, "cos", "sin")]
    if len(exps) != 1 or len(waves) != 1:
        return None
    rest = [f for f in factors if f is not exps[0] and f is not waves[0]]
    if not all(cell.constant(f) for f in rest):
        return None
    env = _envelope(exps[0].args[0], cell)
    if env is None:
        return None
    d, alpha = env
    lin = _affine(waves[0].args[0], d, cell)
    if lin is None:
        return None
    k, phase = lin
    if k is None:
        return None
    if waves[0].attr == "sin":  # sin(x) = cos(x − π/2)
        phase = ir.sub(phase, ir.fconst(math.pi / 2))
    return GaborKernel(n, d, alpha, k, phase, tuple(rest))


def gabor_kernels(root: Node, point: Node) -> list[GaborKernel]:
    """The outermost Gabor-kernel products under `root`, in topological order."""
    cell = _Cell(point)
    found: dict[Node, GaborKernel] = {}
    order = topological(root)
    counts = _wave_counts(order)
    for n in order:
        if n.op == Op.MUL and n.type == ir.FLOAT and counts.get(n, (1, 1)) == (1, 1):
            kernel = _kernel(n, cell)
            if kernel is not None:
                found[n] = kernel
    inner = {a for n in found for a in n.args if a in found}
    return [k for n, k in found.items() if n not in inner]


def kernel_sum(root: Node, point: Node, varies: Callable[[Node], bool]) -> list[GaborKernel]:
    """The kernels of `root` when it is a sum of them: every varying node on the way down is a
    kernel, a sum or difference, or a product or quotient by something constant over a cell
    (so where every kernel is 0 the value is constant). Empty otherwise."""
    cell = _Cell(point)
    kernels = {k.node: k for k in gabor_kernels(root, point)}
    stack, seen = [root], set()
    while stack:
        n = stack.pop()
        if n in seen or n in kernels or not varies(n):
            continue
        seen.add(n)
        if n.op in (Op.ADD, Op.SUB, Op.NEG):
            stack.extend(n.args)
        elif n.op in (Op.MUL, Op.DIV) and cell.constant(n.args[-1]):
            stack.append(n.args[0])
        elif n.op == Op.MUL and cell.constant(n.args[0]):
            stack.append(n.args[1])
        else:
            return []
    return list(kernels.values())
