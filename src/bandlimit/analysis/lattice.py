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

import math
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass

from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.program import InlinedCall

HASH_MULTIPLIER = 1000.0  # |c| in fract(x * c) from which a fract is a hash, not a pattern
HASH_CALLS = frozenset({"fract", "sin", "cos"})


def _big_constant(n: Node) -> bool:
    return n.op == "const" and n.type.scalar == "float" and any(abs(v) >= HASH_MULTIPLIER for v in n.attr)


def hash_input(n: Node) -> Node | None:
    """For a hash output `fract(x * c)` (or `sin`, `cos`, either factor order): x; else None."""
    if n.op != "call" or n.attr not in HASH_CALLS or len(n.args) != 1:
        return None
    arg = n.args[0]
    if arg.op != "mul":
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
    if n.op == "index" and n.args[1].op != "const":
        return [n.args[1]]
    if n.op == "construct" and n.type.scalar in ("int", "uint"):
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
    return frozenset(h for h in hashed if h.op not in ("const", "uniform"))


def cell_indices(root: Node) -> frozenset[Node]:
    """The `floor` nodes that feed a hash: lattice cell indices (constant over a cell)."""
    return frozenset(n for n in hashed_nodes(root) if n.op == "call" and n.attr == "floor")


@dataclass(frozen=True)
class LatticeNoise:
    """An inlined call whose value is lattice noise over the coordinate `lattice`."""

    node: Node  # the call's value
    lattice: Node  # the coordinate whose floor is the cell
    function: str


def _base(n: Node, varies: Callable[[Node], bool]) -> Node:
    """The coordinate under a component pick and constant offsets: `floor(q.x − 0.5)` → q."""
    while True:
        if n.op == "swizzle":
            n = n.args[0]
        elif n.op in ("add", "sub") and not varies(n.args[1]):
            n = n.args[0]
        elif n.op == "add" and not varies(n.args[0]):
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


def lattice_noises(root: Node, point: Node, calls: Mapping[Node, InlinedCall],
                   varies: Callable[[Node], bool], exclude: Collection[Node] = ()) -> list[LatticeNoise]:
    """The outermost inlined calls under `root` that are lattice noise — noise values whose
    value is a smooth interpolation over hashed cells (value, Perlin, Gabor noise, ...);
    calls whose value contains a node of `exclude` (e.g. Gabor kernels, which have exact
    forms of their own) are left out."""
    live = set(topological(root))
    hashed = hashed_nodes(root)
    excluded = set(exclude)
    found: list[LatticeNoise] = []
    covered: set[Node] = set()
    candidates = [(n, c) for n, c in calls.items() if n in live and n.type.scalar == "float"
                  and not n.type.is_array and varies(n) and n not in hashed]
    # largest first, so that a noise built from another noise is kept whole
    sizes = {n: len(topological(n)) for n, _ in candidates}
    for node, call in sorted(candidates, key=lambda nc: -sizes[nc[0]]):
        if node in covered:
            continue
        inside = topological(node)
        if excluded.intersection(inside):
            continue
        floors = [n for n in inside if n.op == "call" and n.attr == "floor" and n in hashed
                  and varies(n.args[0])]
        bases = {_base(f.args[0], varies) for f in floors}
        if len(bases) != 1:
            continue
        lattice = bases.pop()
        if not lattice.type.scalar == "float" or _reaches(node, point, lambda n: n is lattice):
            continue  # depends on the input other than through the lattice coordinate
        floor_set = set(floors)
        if not _reaches(node, lattice, lambda n: n in floor_set):
            continue  # a function of the cell alone (a hash), not an interpolation inside it
        found.append(LatticeNoise(node, lattice, call.name))
        covered.update(inside)
    return sorted(found, key=lambda f: sizes[f.node])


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
    under: set[Node] = set()
    for s in special_set:
        under.update(topological(s))
    return frozenset(under - outside - special_set)


@dataclass(frozen=True)
class NoiseStats:
    """A lattice noise's mean and the frequency `f0` (cycles per lattice unit) of the
    Gaussian attenuation that best models its filtered value (`rewrite/noise.py`)."""

    mean: tuple[float, ...]  # per component
    frequency: float
    std: float  # the largest component's standard deviation over the lattice (inf: unknown)
    measured: bool  # False: the static fallback (range midpoint, DEFAULT_FREQUENCY)


DEFAULT_FREQUENCY = 0.5
CALIBRATION_WIDTH = 0.35  # lattice units: where the fitted attenuation is about 1/2
_GRID, _STEP, _PATCHES, _SCATTERED = 96, 0.125, 4, 32768


def calibrate(noise: LatticeNoise, fallback_mean: float) -> NoiseStats:
    """Sample the noise (numpy, `numeric.py`): its mean and spread over many random cells, and `f0`
    from the least-squares gain `a = Σ(n̂ − m)(n − m) / Σ(n − m)²` of a Gaussian-filtered
    patch (std `CALIBRATION_WIDTH` per axis), `a = exp(−2π² f0² w²)`. Falls back to the
    static estimates when the noise cannot be evaluated (an unsupported op, a uniform)."""
    import numpy as np
    from scipy.ndimage import gaussian_filter

    from bandlimit.analysis.numeric import Unsupported, evaluate

    comps = noise.node.type.components
    fallback = NoiseStats((fallback_mean,) * comps, DEFAULT_FREQUENCY, math.inf, False)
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
        return fallback
    stack = np.stack(patches)
    if not (np.all(np.isfinite(stack)) and np.all(np.isfinite(scattered))):
        return fallback
    spread = np.asarray(scattered, dtype=np.float64)
    mean = spread.mean(axis=0)  # many independent cells
    std = float(np.max(spread.std(axis=0)))
    centred = stack - mean
    sigma_px = CALIBRATION_WIDTH / _STEP
    filtered = np.stack([gaussian_filter(c, (sigma_px, sigma_px if dims > 1 else 0.0, 0.0))
                         for c in centred])
    cut = int(3 * sigma_px) + 1
    inner = (slice(None), slice(cut, -cut), slice(cut, -cut) if dims > 1 else slice(None))
    power = float(np.sum(centred[inner] ** 2))
    if power <= 1e-12:
        return NoiseStats(tuple(float(m) for m in mean), DEFAULT_FREQUENCY, std, True)
    gain = float(np.sum(filtered[inner] * centred[inner])) / power
    gain = min(max(gain, 1e-6), 1.0 - 1e-6)
    frequency = math.sqrt(-math.log(gain) / (2.0 * math.pi**2 * CALIBRATION_WIDTH**2))
    return NoiseStats(tuple(float(m) for m in mean), min(max(frequency, 0.05), 4.0), std, True)
