"""What the builders of band-limited forms may ask of the rewrite pass: a small public protocol.

The pass (`rewrite/bandlimit.py`) implements it; the builders of composite patterns
(`patterns.py`), of the variance model (`moments.py`), of noise (`noise.py`) and of texture
lookups (`texture.py`) take it as their first argument. They import only this module, never the
pass, so the rewrite has no import cycle and no builder reaches into private state.

Everything here is about one rewrite: `rewritten(n)` is the new node of an original node (its
arguments already rewritten, bottom-up), `width(n, site)` the standard deviation of an original
sub-expression under the pixel kernel times the site's coefficient, and `slopes(v)` the
screen-space derivatives of a *rewritten* value (what covariance terms multiply).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Protocol

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.footprint import Footprint
from bandlimit.analysis.lattice import NoiseStats
from bandlimit.ir import Node
from bandlimit.rewrite.options import RewriteOptions


class Switchboard(Protocol):
    """How a site's on/off bit and coefficient enter the IR (constants or uniforms)."""

    def on(self, site: Site) -> Node: ...

    def coefficient(self, site: Site) -> Node: ...


class RewriteContext(Protocol):
    @property
    def options(self) -> RewriteOptions: ...

    @property
    def switches(self) -> Switchboard: ...

    @property
    def footprint(self) -> Footprint: ...

    @property
    def noise_stats(self) -> Mapping[Node, NoiseStats]: ...

    def varies(self, original: Node) -> bool:
        """Whether an original node depends on the spatial input."""
        ...

    def rewritten(self, original: Node) -> Node: ...

    def rebuilt(self, original: Node) -> Node:
        """The rewrite of a node built over original nodes (not itself in the DAG)."""
        ...

    def width(self, original: Node, site: Site) -> Node: ...

    def noise_variance(self, original: Node) -> Node | None:
        """The residual variance of a lattice-noise site's node under the pixel kernel (the
        variance its fade removes, `noise.residual_variance`), or None for any other node."""
        ...

    def helper(self, rule: str, ty: ir.Type, args: Sequence[Node], w: Node, smoothed: Node,
               site: Site | None = None) -> Node:
        """`bl_RULE(args..., w)` (the fract variant chosen by the options, or `site`'s own form
        where the error–cost search picked one), with its `_dx` twin recorded for covariance
        terms; `smoothed` is the rewritten smoothed argument."""
        ...

    def chain_rule(self, call: Node, slope: Node, smoothed: Node) -> None:
        """Record d call / d smoothed = `slope` for a helper call built by hand."""
        ...

    def record(self, site: Site, rule: str, smoothed: Node) -> None:
        """Which rule (or pattern) replaced a call site, over which original argument (the
        exactness table reads it); the first record of a site wins."""
        ...

    def composed(self, site: Site, n: Node) -> Node:
        """The general form of a call site: its own rule's helper over the rewritten arguments."""
        ...

    def covariance(self, a: Node, b: Node, within: bool = False) -> Node | None:
        """The first-order covariance of two rewritten values per unit σ², or None if either
        has no slope (`within`: with a shutter, of one part of it, beside `joint`)."""
        ...

    def joint(self, a: Node, b: Node) -> Node | None:
        """With a shutter, E[a·b] over its parts (both factors at the same instant), or None."""
        ...

    def slopes(self, value: Node) -> tuple[Node | None, Node | None]: ...
