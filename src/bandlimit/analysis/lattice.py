"""Hashes and lattice noise: which nodes feed a hash, and which inlined calls are lattice noise.

Procedural randomness is a *hash* of a lattice cell: `fract(sin(dot(c, k)) * 43758.5453)`,
an integer conversion feeding bit operations, or a lookup in a permutation table. Band-limiting
anything that feeds a hash is meaningless: a smoothed cell index hashes to garbage (the paper's
"lookup tables" limitation, §6). Three side tables:

- `hash_nodes`: the hash outputs, `fract`/`sin`/`cos` of an argument scaled by a constant of
  magnitude ≥ `HASH_MULTIPLIER`. Their slope is that of noise, not of a pattern: the
  derivative analysis gives them none (they are constant over a cell).
- `hashed_nodes`: every node whose value reaches a hash (the argument of a hash output, the
  index of an array lookup, a float converted to an integer) — never a candidate site.
- `lattice_noises`: the inlined user calls that are lattice noise (value, Perlin, ...): the
  call's value depends on the spatial input only through one *lattice coordinate* `l`, hashes
  `floor(l)` (the cell), and also depends on `l` other than through `floor` (interpolation
  inside the cell). Such a value is band-limited per octave by its Gaussian attenuation
  (`rewrite/noise.py`); what it is made of is not a site of its own.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass

from bandlimit.ir import Node
from bandlimit.ir.node import topological, unvisited
from bandlimit.ir.ops import Op
from bandlimit.ir.program import InlinedCall

HASH_MULTIPLIER = 1000.0  # |c| in fract(x * c) from which a fract is a hash, not a pattern
HASH_CALLS = frozenset({"fract", "sin", "cos"})


def _big_constant(n: Node) -> bool:
    return (n.op == Op.CONST and n.type.scalar == "float"
            and any(abs(v) >= HASH_MULTIPLIER for v in n.attr))


def hash_input(n: Node) -> Node | None:
    """For a hash output `fract(x * c)` (or `sin`, `cos`, either factor order): x; else None."""
    if n.op != Op.CALL or n.attr not in HASH_CALLS or len(n.args) != 1:
        return None
    arg = n.args[0]
    if arg.op != Op.MUL:
        return None
    a, b = arg.args
    if _big_constant(b):
        return a
    if _big_constant(a):
        return b
    return None


def hash_nodes(root: Node) -> frozenset[Node]:
    return frozenset(n for n in topological(root) if hash_input(n) is not None)


def _hashed_operands(n: Node) -> list[Node]:
    if hash_input(n) is not None:
        return [n.args[0]]
    if n.op == Op.INDEX and n.args[1].op != Op.CONST:
        return [n.args[1]]
    if n.op == Op.CONSTRUCT and n.type.scalar in ("int", "uint"):
        return [a for a in n.args if a.type.scalar == "float"]
    return []


def hashed_nodes(root: Node) -> frozenset[Node]:
    """Every node whose value flows into a hash (the closure of the hashed operands over args)."""
    order = topological(root)
    hashed: set[Node] = set()
    for n in reversed(order):  # users before arguments
        if n in hashed:
            hashed.update(n.args)
        else:
            hashed.update(_hashed_operands(n))
    return frozenset(h for h in hashed if h.op not in (Op.CONST, Op.UNIFORM))


def cell_indices(root: Node) -> frozenset[Node]:
    """The `floor` nodes that feed a hash: lattice cell indices (constant over a cell)."""
    return frozenset(n for n in hashed_nodes(root) if n.op == Op.CALL and n.attr == "floor")


@dataclass(frozen=True)
class LatticeNoise:
    """An inlined call whose value is lattice noise over the coordinate `lattice`."""

    node: Node  # the call's value
    lattice: Node  # the coordinate whose floor is the cell
    function: str


def _base(n: Node, varies: Callable[[Node], bool]) -> Node:
    """The coordinate under a component pick and constant offsets: `floor(q.x − 0.5)` → q."""
    while True:
        if n.op == Op.SWIZZLE:
            n = n.args[0]
        elif n.op in (Op.ADD, Op.SUB) and not varies(n.args[1]):
            n = n.args[0]
        elif n.op == Op.ADD and not varies(n.args[0]):
            n = n.args[1]
        else:
            return n


def _reaches(root: Node, target: Node, stop: Callable[[Node], bool]) -> bool:
    """Whether a path from `root` reaches `target` without passing through a `stop` node."""
    seen: set[Node] = set()
    stack = [root]
    while stack:
        n = stack.pop()
        if n is target:
            return True
        if n in seen or stop(n):
            continue
        seen.add(n)
        stack.extend(n.args)
    return False


def _marked_closure(order: list[Node], marked: Callable[[Node], bool]) -> set[Node]:
    """The nodes of `order` (arguments first) that are marked or have a marked descendant."""
    above: set[Node] = set()
    for n in order:
        if marked(n) or any(a in above for a in n.args):
            above.add(n)
    return above


def _cell_floors(node: Node, hashed: Collection[Node], varies: Callable[[Node], bool],
                 toward: Collection[Node]) -> list[Node]:
    """The hashed, varying `floor`s under `node`, walking only the nodes `toward` them."""
    floors: list[Node] = []
    seen: set[Node] = set()
    stack = [node]
    while stack:
        n = stack.pop()
        if n in seen or n not in toward:
            continue
        seen.add(n)
        if n.op == Op.CALL and n.attr == "floor" and n in hashed and varies(n.args[0]):
            floors.append(n)
        stack.extend(n.args)
    return floors


def _cover(node: Node, covered: set[Node]) -> None:
    """Add `node`'s sub-DAG to `covered`, which is closed under arguments (so a covered node's
    arguments need no second visit: covering every noise costs one walk of the DAG in all)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if n not in covered:
            covered.add(n)
            stack.extend(n.args)


def _affine_step(n: Node, affine: Callable[[Node], bool],
                 varies: Callable[[Node], bool]) -> bool:
    """Whether `n` is an affine op of affine arguments (sums, constant multiples and quotients,
    dots with constants, picks and constructions)."""
    if n.op in (Op.ADD, Op.SUB, Op.NEG, Op.SWIZZLE, Op.CONSTRUCT):
        return all(affine(a) for a in n.args)
    if n.op == Op.MUL or n.op == Op.CALL and n.attr == "dot" and len(n.args) == 2:
        a, b = n.args
        return not varies(a) and affine(b) or not varies(b) and affine(a)
    if n.op == Op.DIV:
        return not varies(n.args[1]) and affine(n.args[0])
    return False


def _affine_nodes(order: list[Node], x: Node, varies: Callable[[Node], bool]) -> set[Node]:
    """The varying nodes of `order` (arguments first) that are affine functions of `x`."""
    affine: set[Node] = {x}
    for n in order:
        if varies(n) and _affine_step(n, lambda a: a in affine or not varies(a), varies):
            affine.add(n)
    return affine


def _skewed_lattice(node: Node, cell: Node, argument: Node | None,
                    varies: Callable[[Node], bool]) -> Node | None:
    """The call's argument `v` when the one floored coordinate is an affine map of it and the
    value reads `v` only through such maps that are floored or offset by the cell: simplex
    noise's skewed cells `floor(v + dot(v, vec2(K1)))` and corner offsets `v − i + …` (the
    floored coordinate is not the one the noise is stationary in, `v`, which is what its fade
    is measured in). Not a function that draws a noise of `v` and also reads `v` itself
    (`length(v)`, `atan(v.y, v.x)`: a shape with a noisy border), nor one of several floored
    coordinates (an fBm's octaves are each affine in the fBm's argument too)."""
    if argument is None:
        return None
    affine = _affine_nodes(topological(node), argument, varies)
    if cell not in affine:
        return None
    for n in topological(node):
        if n in affine or n.op == Op.CALL and n.attr == "floor":
            continue
        if any(a in affine for a in n.args) and not _affine_step(n, lambda a: True, varies):
            return None  # reads an affine map of `v` other than as a cell or an offset
    return argument


def _interpolates(node: Node, point: Node, lattice: Node, floors: list[Node]) -> bool:
    """Whether `node` depends on the input only through `lattice` and on `lattice` other than
    through the cell floors (an interpolation inside the cell, not a function of the cell)."""
    if lattice.type.scalar != "float":
        return False
    if lattice is not point and _reaches(node, point, lambda n: n is lattice):
        return False  # depends on the input other than through the lattice coordinate
    floor_set = set(floors)
    return _reaches(node, lattice, lambda n: n in floor_set)


def _lattice_of(node: Node, point: Node, floors: list[Node], varies: Callable[[Node], bool],
                argument: Node | None = None) -> Node | None:
    """The one lattice coordinate of a candidate's cell floors — the one floored coordinate, else
    (`_skewed_lattice`) the call's `argument` — if the value interpolates over it."""
    bases = {_base(f.args[0], varies) for f in floors}
    if len(bases) != 1:
        return None
    cell = bases.pop()
    skewed = _skewed_lattice(node, cell, argument, varies)
    candidates = [cell] if skewed is None or skewed is cell else [cell, skewed]
    return next((c for c in candidates if _interpolates(node, point, c, floors)), None)


def _argument(call: InlinedCall, varies: Callable[[Node], bool],
              present: Collection[Node]) -> Node | None:
    """The call's one varying argument among the `present` nodes (None: none or several; an
    argument the function never reads is not in the DAG)."""
    varying = [a for a in call.args if a is not None and a in present and varies(a)]
    return varying[0] if len(varying) == 1 else None


def lattice_noises(root: Node, point: Node, calls: Mapping[Node, InlinedCall],
                   varies: Callable[[Node], bool],
                   exclude: Collection[Node] = (),
                   hashed: frozenset[Node] | None = None) -> list[LatticeNoise]:
    """The outermost inlined calls under `root` that are lattice noise — noise values whose
    value is a smooth interpolation over hashed cells (value, Perlin, Gabor noise, ...);
    calls whose value contains a node of `exclude` (e.g. Gabor kernels, which have exact
    forms of their own) are left out; `hashed` (default `hashed_nodes`) is what feeds a hash.
    In topological order (inner ones first).

    The side tables are one pass over the DAG each, and a candidate walks only the part of its
    sub-DAG that leads to a cell floor or lies above its lattice coordinate — not the chain of
    domain transforms below each octave of an fBm, which made this quadratic in the octaves."""
    order = topological(root)
    position = {n: i for i, n in enumerate(order)}
    hashed = hashed_nodes(root) if hashed is None else hashed
    excluded = set(exclude)
    tainted = _marked_closure(order, lambda n: n in excluded)
    toward_floors = _marked_closure(order, lambda n: n.op == Op.CALL and n.attr == "floor"
                                    and n in hashed)
    found: list[LatticeNoise] = []
    covered: set[Node] = set()
    candidates = [(n, c) for n, c in calls.items() if n in position and n.type.scalar == "float"
                  and not n.type.is_array and varies(n) and n not in hashed]
    # users before their arguments, so that a noise built from another noise is kept whole
    for node, call in sorted(candidates, key=lambda c: -position[c[0]]):
        if node in covered or node in tainted:
            continue
        floors = _cell_floors(node, hashed, varies, toward_floors)
        lattice = _lattice_of(node, point, floors, varies, _argument(call, varies, position))
        if lattice is None:
            continue
        found.append(LatticeNoise(node, lattice, call.name))
        _cover(node, covered)
    # The found calls never nest (a call inside a found one is covered), so any fixed order
    # would do for the callers; arguments-first keeps "inner first" without sizing sub-DAGs.
    return sorted(found, key=lambda f: position[f.node])


def interior(root: Node, special: Collection[Node]) -> frozenset[Node]:
    """Nodes under the `special` nodes that are reachable from `root` only through them."""
    special_set = set(special)
    outside: set[Node] = set()
    stack = [root]
    while stack:
        n = stack.pop()
        if n in outside:
            continue
        outside.add(n)
        if n not in special_set:
            stack.extend(n.args)
    under = set(topological(list(special_set))) if special_set else set()
    return frozenset(under - outside - special_set)


@dataclass(frozen=True)
class NoiseStats:
    """A lattice noise's mean and the frequency `f0` (cycles per lattice unit) of the
    Gaussian attenuation that best models its filtered value (`rewrite/noise.py`)."""

    mean: tuple[float, ...]  # per component
    frequency: float
    std: float  # the largest component's standard deviation over the lattice (inf: unknown)
    measured: bool  # False: the static fallback (range midpoint, DEFAULT_FREQUENCY)
    # that component's mean absolute deviation E|n − m| (nan: unknown); 2D simplex noise is
    # nearly uniform in shape (kurtosis 1.85): 0.863σ, not the Gaussian's 0.798σ
    deviation: float = math.nan


DEFAULT_FREQUENCY = 0.5
CALIBRATION_WIDTH = 0.35  # lattice units: where the fitted attenuation is about 1/2
_GRID, _STEP, _PATCHES, _SCATTERED = 96, 0.125, 4, 32768
_LATTICE_VARIABLE = "bl_lattice"  # `_as_function`'s bound variable (no shader input is bl_*)


def calibrate(noise: LatticeNoise, fallback_mean: float) -> NoiseStats:
    """The noise's statistics (`measure`), or the static fallback when it cannot be measured.
    Memoized on the noise as a function of its lattice coordinate: every octave of an fBm is
    the same function of a different coordinate, so it is sampled once, not once per octave."""
    variable = Node("input", noise.lattice.type, (), _LATTICE_VARIABLE)
    stats = _measure_function(_as_function(noise.node, noise.lattice, variable), variable)
    if stats is not None:
        return stats
    mean = (fallback_mean,) * noise.node.type.components
    return NoiseStats(mean, DEFAULT_FREQUENCY, math.inf, False)


def _as_function(node: Node, lattice: Node, variable: Node) -> Node:
    """`node` with `lattice` replaced by `variable`: the same node for equal functions of
    different coordinates (nodes are interned). Only the part above `lattice` is rebuilt."""
    new: dict[Node, Node] = {lattice: variable}
    for n in unvisited(node, new):
        args = tuple(new[a] for a in n.args)
        new[n] = n if args == n.args else Node(n.op, n.type, args, n.attr)
    return new[node]


@functools.lru_cache(maxsize=256)
def _measure_function(function: Node, variable: Node) -> NoiseStats | None:
    return measure(LatticeNoise(function, variable, ""))


def measure(noise: LatticeNoise) -> NoiseStats | None:
    """Sample the noise (numpy, `numeric.py`): its mean and spread over many random cells, and `f0`
    from the least-squares gain `a = Σ(n̂ − m)(n − m) / Σ(n − m)²` of a Gaussian-filtered
    patch (std `CALIBRATION_WIDTH` per axis), `a = exp(−2π² f0² w²)`. Falls back to the
    static estimates (None) when the noise cannot be evaluated (an unsupported op, a uniform)."""
    import numpy as np
    from scipy.ndimage import gaussian_filter

    from bandlimit.analysis.numeric import Unsupported, evaluate

    comps = noise.node.type.components
    dims = noise.lattice.type.n
    rng = np.random.default_rng(12345)
    axis = (np.arange(_GRID) * _STEP).astype(np.float64)
    gx, gy = np.meshgrid(axis, axis, indexing="ij")
    patches = []
    try:
        for _ in range(_PATCHES):
            base = rng.uniform(-500.0, 500.0, size=dims)
            coords = np.tile(base, (_GRID * _GRID, 1))
            coords[:, 0] += gx.ravel()
            if dims > 1:
                coords[:, 1] += gy.ravel()
            values = evaluate(noise.node, {noise.lattice: coords.astype(np.float32)})
            patches.append(np.asarray(values, dtype=np.float64).reshape(_GRID, _GRID, comps))
        scattered = evaluate(noise.node, {noise.lattice: rng.uniform(
            -200.0, 200.0, size=(_SCATTERED, dims)).astype(np.float32)})
    except (Unsupported, ValueError, IndexError, TypeError):
        return None
    stack = np.stack(patches)
    if not (np.all(np.isfinite(stack)) and np.all(np.isfinite(scattered))):
        return None
    spread = np.asarray(scattered, dtype=np.float64)
    mean = spread.mean(axis=0)  # many independent cells
    columns = spread.reshape(len(spread), -1)
    widest = int(np.argmax(columns.std(axis=0)))
    std = float(columns[:, widest].std())
    deviation = float(np.abs(columns[:, widest] - columns[:, widest].mean()).mean())
    centred = stack - mean
    sigma_px = CALIBRATION_WIDTH / _STEP
    filtered = np.stack([gaussian_filter(c, (sigma_px, sigma_px if dims > 1 else 0.0, 0.0))
                         for c in centred])
    cut = int(3 * sigma_px) + 1
    inner = (slice(None), slice(cut, -cut), slice(cut, -cut) if dims > 1 else slice(None))
    power = float(np.sum(centred[inner] ** 2))
    if power <= 1e-12:
        return NoiseStats(tuple(float(m) for m in mean), DEFAULT_FREQUENCY, std, True, deviation)
    gain = float(np.sum(filtered[inner] * centred[inner])) / power
    gain = min(max(gain, 1e-6), 1.0 - 1e-6)
    frequency = math.sqrt(-math.log(gain) / (2.0 * math.pi**2 * CALIBRATION_WIDTH**2))
    return NoiseStats(tuple(float(m) for m in mean), min(max(frequency, 0.05), 4.0), std, True,
                      deviation)
