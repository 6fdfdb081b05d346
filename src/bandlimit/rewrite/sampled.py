"""The sampled rule: what has no closed form is averaged over k offsets inside its footprint.

Some sub-expressions have no band-limited form a rule could derive: the min-distance reduction
of a Voronoi loop (F1, F2 and the nearest cell's point, unrolled into chains of `min`, `max`
or φ-merges), or an arbitrary per-cell value made by a hash of cell ids. As Yang & Barnes 2018
do with their Monte Carlo rule, such a *sampled site* re-evaluates only that sub-expression at
k fixed offsets of the spatial input and averages:

    E[f(p)] ≈ (1/k) Σ_i f(p + σ·c·(o_i.x·dpdx + o_i.y·dpdy)),

with σ the pixel kernel's standard deviation (`RewriteOptions.sigma`, the one every other rule
uses), c the site's coefficient (tuned like any width coefficient) and o_i the stratified
offsets of a unit 2D Gaussian below. The rest of the shader stays band-limited analytically,
so this costs k copies of the residue, not 16 copies of the whole shader.

Offsets (`offsets(k)`): the unit Gaussian's radius is split into rings of equal probability
(k // 3 rings, at least one, the points spread evenly among them); ring j holds a regular
polygon at the root-mean-square radius of its stratum, turned by atan(1/2) (the rotated grid's
angle: no two of four points share a row or column) plus j golden angles. So the set
has mean 0 and covariance exactly I for any ring of three or more points (for k = 2, one
antithetic pair on the diagonal: per-axis variance 1, correlation 1), and is deterministic.

Eligible sites (`sampled_roots`), found only under `RewriteOptions.sampled`:

- *reductions*: a `min`/`max` of two varying floats or a φ-merge on a varying condition that
  ends a chain of at least `MIN_CHAIN` such nodes (a loop's running minimum; a single
  `min(a, b)` of two SDFs is not one) and whose value is used outside the chain;
- *per-cell values*: a maximal piecewise-constant float value built on a hash
  (`analysis/value_structure.py`), e.g. a random colour per tile, not under a reduction and
  not meeting the point inside its cell (`_meets_position`);
- *their downstream*: a maximal value that depends on the input only through those and is not
  affine in them (the crack line `smoothstep(0.0, 0.1, sqrt(f2) − sqrt(f1))`): a second,
  heavier choice for the same residue, since a smooth rule on the sampled mean of F2 − F1 still
  double-counts the spread; when that value is the whole output, the site is k-sample
  supersampling with the stratified offsets, at k/16 of the baseline's cost.

None lies inside a Gabor or lattice-noise site (`rewrite/sites.py`); a reduction inside a
noise still gives its downstream beyond the noise. The sites are numbered after every other
site, so turning the rule on leaves the other sites' indices (and the search's genomes) as
they were.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection, Mapping, Sequence

import bandlimit.ir as ir
from bandlimit.analysis.footprint import ScreenInputs
from bandlimit.analysis.lattice import interior
from bandlimit.analysis.value_structure import Structure, ValueStructure
from bandlimit.defaults import SAMPLES_DEFAULT, SAMPLES_MAX, SAMPLES_MIN
from bandlimit.ir import Node
from bandlimit.ir.node import rebuild, topological
from bandlimit.ir.ops import Op

MIN_SAMPLES, MAX_SAMPLES = SAMPLES_MIN, SAMPLES_MAX  # the per-site choice
DEFAULT_SAMPLES = SAMPLES_DEFAULT  # measured: docs/builtins.md, "Sampled sites"
MIN_CHAIN = 3  # reductions shorter than this are SDF combinators, not loops
_GOLDEN = math.pi * (3.0 - math.sqrt(5.0))  # the golden angle, in radians
_TURN = math.atan(0.5)  # the first ring's rotation: no two points on one row or column (RGSS)

Varies = Callable[[Node], bool]
_LINEAR = frozenset({Op.ADD, Op.SUB, Op.NEG, Op.SWIZZLE, Op.CONSTRUCT})
_CARRIERS = frozenset({Op.SWIZZLE, Op.CONSTRUCT, Op.LT, Op.LE, Op.GT, Op.GE})


def check_samples(k: int) -> int:
    """`k` if it is a sample count the sampled rule accepts, else ValueError."""
    if not MIN_SAMPLES <= k <= MAX_SAMPLES:
        raise ValueError(f"a sampled site takes {MIN_SAMPLES} to {MAX_SAMPLES} samples, got {k}")
    return k


def _ring_sizes(k: int) -> list[int]:
    rings = max(1, k // 3)
    return [k // rings + (1 if j >= rings - k % rings else 0) for j in range(rings)]


def _stratum_mean_square(lo: float, hi: float) -> float:
    """E[r² | F(r²) ∈ [lo, hi]] for r² ~ Exp(mean 2) (a unit 2D Gaussian's squared radius):
    2·(H(hi) − H(lo))/(hi − lo) with H(u) = (1 − u)·ln(1 − u) + u, the integral of −ln(1 − u)."""
    def h(u: float) -> float:
        return u if u >= 1.0 else (1.0 - u) * math.log(1.0 - u) + u
    return 2.0 * (h(hi) - h(lo)) / (hi - lo)


def offsets(k: int) -> tuple[tuple[float, float], ...]:
    """k stratified offsets of a unit 2D Gaussian (the module docstring says how); any k ≥ 2
    (the tests take more than the rule allows, to show convergence)."""
    if k < 2:
        raise ValueError(f"offsets need at least 2 points, got {k}")
    out: list[tuple[float, float]] = []
    done = 0
    for j, size in enumerate(_ring_sizes(k)):
        radius = math.sqrt(_stratum_mean_square(done / k, (done + size) / k))
        turn = math.pi / 4.0 if size == 2 else _TURN + j * _GOLDEN
        for i in range(size):
            angle = turn + 2.0 * math.pi * i / size
            out.append((radius * math.cos(angle), radius * math.sin(angle)))
        done += size
    return tuple(out)


def substitute(node: Node, point: Node, moved: Node) -> Node:
    """`node` with the spatial input replaced by `moved` (the IR slice from the input to the
    node duplicated; what does not depend on the input stays shared)."""
    return rebuild(node, lambda old, _: moved if old is point else None)


def sampled_mean(node: Node, screen: ScreenInputs, spread: Node, k: int) -> Node:
    """The average of `node` at `offsets(k)` scaled by `spread` (σ times the site's
    coefficient) along the input's screen derivatives (any k ≥ 2: the rewrite checks that a
    site's k is one the rule allows, `check_samples`)."""
    point = screen.point
    dx = ir.mul(screen.seed(screen.dpdx), spread)
    dy = ir.mul(screen.seed(screen.dpdy), spread)
    total: Node | None = None
    for ox, oy in offsets(k):
        moved = ir.add(point, ir.add(ir.mul(dx, ir.fconst(ox)), ir.mul(dy, ir.fconst(oy))))
        value = substitute(node, point, moved)
        total = value if total is None else ir.add(total, value)
    assert total is not None
    return ir.mul(total, ir.fconst(1.0 / k))


# -- eligibility -----------------------------------------------------------------------------

def _float(n: Node) -> bool:
    return n.type.scalar == "float" and not n.type.is_matrix and not n.type.is_array


def _reduction(n: Node, varies: Varies) -> bool:
    """A min/max of two varying values or a φ-merge on a varying condition."""
    if not _float(n) or not varies(n):
        return False
    if n.op == Op.CALL and n.attr in ("min", "max") and len(n.args) == 2:
        return varies(n.args[0]) and varies(n.args[1])
    return n.op == Op.SELECT and varies(n.args[0])


def _users(order: Sequence[Node]) -> dict[Node, list[Node]]:
    users: dict[Node, list[Node]] = {n: [] for n in order}
    for n in order:
        for a in set(n.args):
            users[a].append(n)
    return users


def reduction_roots(order: Sequence[Node], users: Mapping[Node, list[Node]],
                    varies: Varies) -> list[Node]:
    """The reductions that end chains of at least `MIN_CHAIN` and whose value leaves them. A
    chain runs through swizzles, constructors and comparisons too: `d.xy = min(d.xy, d.zw)`
    rebuilds the vector around the reduction (webgl-noise's cellular2x2), and a running F1
    feeds the next φ-merge's condition (`if (d < f1)`)."""
    depth: dict[Node, int] = {}
    carried: dict[Node, int] = {}  # swizzles, constructors, comparisons of reductions
    for n in order:
        below = max((depth.get(a, carried.get(a, 0)) for a in n.args), default=0)
        if _reduction(n, varies):
            depth[n] = 1 + below
        elif n.op in _CARRIERS and below:
            carried[n] = below

    def leaves_the_chain(n: Node) -> bool:
        stack, seen = list(users[n]), set()
        if not stack:
            return True  # the result itself
        while stack:
            u = stack.pop()
            if u not in depth and u not in carried or not users[u]:
                return True
            if u in carried and u not in seen:
                seen.add(u)
                stack.extend(users[u])
        return False

    return [n for n, d in depth.items() if d >= MIN_CHAIN and leaves_the_chain(n)]


def per_cell_roots(order: Sequence[Node], users: Mapping[Node, list[Node]],
                   structure: ValueStructure) -> list[Node]:
    """Maximal piecewise-constant float values with a hash under them (a step of one, a
    truchet tile's orientation, is one too) that meet no point inside their cell."""
    hashy: set[Node] = set()
    for n in order:
        if n in structure.hashes or any(a in hashy for a in n.args):
            if Structure.UNIFORM < structure.of(n) <= Structure.PIECEWISE:
                hashy.add(n)
    return [n for n in order if n in hashy and _float(n)
            and not any(u in hashy for u in users[n])
            and not _meets_position(n, users, structure)]


def _meets_position(value: Node, users: Mapping[Node, list[Node]],
                    structure: ValueStructure) -> bool:
    """Whether a per-cell value reaches anything but sums, uniform scalings, constructors and
    φ-branches on its way to the output: a call, a comparison or a product with a varying
    value. There it meets the point inside the cell (`length(fract(p) − c)`, a Voronoi
    neighbour's weight), and its mean alone mixes neighbouring cells' geometry: on the Book of
    Shaders' voronoise (50 such values, `o.z * ww`) sampling them made L2 0.86 from 0.41."""
    stack, seen = list(users[value]), set()
    while stack:
        u = stack.pop()
        if u in seen:
            continue
        seen.add(u)
        if u.op in (Op.MUL, Op.DIV):
            linear = all(a in seen or a is value or structure.of(a) == Structure.UNIFORM
                         for a in u.args)
            if not linear:
                return True
        elif u.op not in _LINEAR and u.op != Op.SELECT:  # a float reaches a φ by a branch
            return True
        stack.extend(users[u])
    return False


def downstream_roots(order: Sequence[Node], users: Mapping[Node, list[Node]],
                     roots: Collection[Node], varies: Varies) -> list[Node]:
    """The maximal float values that depend on the spatial input only through `roots` and are
    not affine in them (`smoothstep(0.0, 0.1, sqrt(f2) − sqrt(f1))`): sampling such a value
    averages the nonlinear function too, not only its argument."""
    through: set[Node] = set()
    bent: set[Node] = set()  # through nodes with a call or φ-merge between them and the roots
    for n in order:
        moving = [a for a in n.args if varies(a)]
        if n in roots or not moving or not all(a in roots or a in through for a in moving):
            continue
        through.add(n)
        if n.op in (Op.CALL, Op.SELECT) or any(a in bent for a in moving):
            bent.add(n)
    return [n for n in order if n in bent and _float(n)
            and not any(u in through or u in roots for u in users[n])]


def sampled_roots(root: Node, varies: Varies, structure: ValueStructure | None,
                  taken: Collection[Node]) -> list[Node]:
    """The sampled sites' nodes under `root`, in topological order: reductions, (with the
    value structure) per-cell values not under a reduction, and what depends on the input only
    through those; none of them in `taken` (the special sites and what lies inside them)."""
    order = topological(root)
    users = _users(order)
    every = reduction_roots(order, users, varies)
    chains = [n for n in every if n not in taken]
    cells = per_cell_roots(order, users, structure) if structure is not None else []
    under = interior(root, chains) if chains else frozenset()
    found = set(chains) | {n for n in cells if n not in under and n not in taken}
    # a reduction inside a noise site is no site itself, but what depends on the input only
    # through it is, outside the noise: sampled from the original, it replaces the noise's
    # form (a real alternative for verification, not a tie)
    found |= {n for n in downstream_roots(order, users, found | set(every), varies)
              if n not in taken}
    return [n for n in order if n in found]
