"""Which sites and footprint coefficients the search variant reads under a genome.

The search variant (`UniformSwitches`) gates every site by its switch `bl_site_on[i] > 0.5` and
scales the site's width by `bl_site_coef[i]`. A genome fixes every switch, so walking the
variant's DAG from its root and following, at each gated select, only the branch the genome
picks reaches exactly what the rewrite with those switches as constants builds (that rewrite
folds the same selects away, and the builders simplify nothing else on a constant switch). One
rewrite thus answers for every genome, and the search needs no second one:

- `slots[i]`: site `i`'s coefficient slot (its index into `bl_site_coef`), or None where its
  band-limited form takes no width of its own (a square modelled by its moments, a product by
  its covariance): there is nothing to tune there. A specialized output reads no slots at all.
- `coefficients(genome)`: the slots read under `genome`. A fract whose only use is a square
  computed from its moments (`moments.py`) is replaced but dead there, and tuning its
  coefficient would only spend Nelder–Mead's evaluations.
- `switches(genome)`: the sites whose switch is read under `genome`; flipping any other bit
  leaves the output unchanged.

A pure walk of the IR: no analysis runs again.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from bandlimit.analysis.candidates import Site
from bandlimit.ir import Node, topological
from bandlimit.ir.ops import Op
from bandlimit.rewrite.bandlimit import UniformSwitches

Genome = Sequence[bool]


@dataclass(frozen=True)
class _Reach:
    coefficients: frozenset[int]
    switches: frozenset[int]


@dataclass(frozen=True)
class SiteLiveness:
    """The switches and coefficient reads of one rewritten DAG (see the module's note)."""

    root: Node
    count: int  # sites, so the bits a genome must have
    gates: Mapping[Node, int]  # a site's switch condition -> the site's index
    reads: Mapping[Node, int]  # a site's coefficient read -> the site's index
    slots: tuple[int | None, ...]

    @classmethod
    def of(cls, root: Node, sites: Sequence[Site]) -> SiteLiveness:
        # The switch and coefficient nodes come from `UniformSwitches` itself, so this module
        # does not restate how the search variant encodes them (nodes are hash-consed).
        switches = UniformSwitches(len(sites))
        gates = {switches.on(s): s.index for s in sites}
        reads = {switches.coefficient(s): s.index for s in sites}
        found = {reads[n] for n in topological(root) if n in reads}
        slots = tuple(i if i in found else None for i in range(len(sites)))
        return cls(root, len(sites), gates, reads, slots)

    @property
    def tunable(self) -> frozenset[int]:
        """The sites with a coefficient slot (read under some genome)."""
        return frozenset(i for i in self.slots if i is not None)

    def coefficients(self, genome: Genome) -> frozenset[int]:
        """The coefficient slots the output reads under `genome`."""
        return self._reach(genome).coefficients

    def switches(self, genome: Genome) -> frozenset[int]:
        """The sites whose switch decides the output under the rest of `genome`."""
        return self._reach(genome).switches

    def _reach(self, genome: Genome) -> _Reach:
        if len(genome) != self.count:
            raise ValueError(f"a genome of {len(genome)} bits for {self.count} sites")
        coefficients: set[int] = set()
        switches: set[int] = set()
        seen: set[Node] = set()
        stack = [self.root]
        while stack:
            n = stack.pop()
            if n in seen:
                continue
            seen.add(n)
            if n in self.reads:
                coefficients.add(self.reads[n])
            elif n in self.gates:  # a switch inside a condition the genome does not decide
                switches.add(self.gates[n])
            elif n.op == Op.SELECT and (decided := self._decide(n.args[0], genome)) is not None:
                value, read = decided
                switches |= read
                stack.append(n.args[1] if value else n.args[2])
            else:
                stack.extend(n.args)
        return _Reach(frozenset(coefficients), frozenset(switches))

    def _decide(self, cond: Node, genome: Genome) -> tuple[bool, frozenset[int]] | None:
        """The value of a condition built only of switches (with and, or, not) and the switches
        it read; None for any other condition."""
        if cond in self.gates:
            i = self.gates[cond]
            return bool(genome[i]), frozenset({i})
        if cond.op not in (Op.AND, Op.OR, Op.NOT):
            return None
        parts = [self._decide(a, genome) for a in cond.args]
        if any(p is None for p in parts):
            return None
        values = [p[0] for p in parts if p is not None]
        read = frozenset().union(*(p[1] for p in parts if p is not None))
        if cond.op == Op.NOT:
            return not values[0], read
        return (all(values) if cond.op == Op.AND else any(values)), read
