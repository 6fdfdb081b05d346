"""How a site's on/off bit and coefficient enter the IR.

`Switches` are constants (the specialized output; selects on constant conditions fold away, so
an unchosen site costs nothing); `UniformSwitches` read every site's bit and coefficient from
`uniform float bl_site_on[N], bl_site_coef[N]` (the search variant: one compile, every genome a
uniform upload).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.ir import Node
from bandlimit.rewrite.sampled import check_samples

SITE_ON = "bl_site_on"
SITE_COEF = "bl_site_coef"


class Switches:
    """Constant switches: the sites in `chosen` are on, with their coefficients."""

    def __init__(self, chosen: Sequence[int], coefficients: Mapping[int, float] | None = None,
                 samples: Mapping[int, int] | None = None):
        self.chosen = frozenset(chosen)
        self.coefficients = dict(coefficients or {})
        self.samples = dict(samples or {})  # a sampled site's k, where not the default

    def samples_at(self, site: Site, default: int) -> int:
        """How many offsets a sampled site averages (a count, not a uniform: it shapes the IR)."""
        return check_samples(self.samples.get(site.index, default))

    def on(self, site: Site) -> Node:
        return ir.bconst(site.index in self.chosen)

    def coefficient(self, site: Site) -> Node:
        return ir.fconst(self.coefficients.get(site.index, 1.0))


class UniformSwitches(Switches):
    """Every site's bit and coefficient read from `uniform float bl_site_on[N], bl_site_coef[N]`."""

    def __init__(self, count: int, samples: Mapping[int, int] | None = None):
        super().__init__((), samples=samples)
        n = max(count, 1)
        self.on_array = ir.uniform(SITE_ON, ir.FLOAT.array_of(n))
        self.coef_array = ir.uniform(SITE_COEF, ir.FLOAT.array_of(n))

    def on(self, site: Site) -> Node:
        return ir.binary("gt", ir.index(self.on_array, ir.iconst(site.index)), ir.fconst(0.5))

    def coefficient(self, site: Site) -> Node:
        return ir.index(self.coef_array, ir.iconst(site.index))
