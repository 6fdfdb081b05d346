"""The rewrite's options: which footprint model, which rules and site kinds, which fract."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from bandlimit.analysis.footprint import FootprintModel
from bandlimit.analysis.time_kernel import DEFAULT_SHUTTER_STEPS, check_shutter
from bandlimit.defaults import SIGMA
from bandlimit.rewrite.sampled import DEFAULT_SAMPLES, check_samples

FractVariant = Literal["fourier", "box", "tent"]
# a site's own form (the error–cost search's genes 2…): a fract variant, or "cheap", the no-exp
# box or smoothstep form of any rule that has one (`fract_cheap`, `floor_cheap`, ...; rules.py)
# over the footprint, or "cheap_model", that form over the width of the cheap variance model
# (moments of fract under the same box, `bl_fract_moments_cheap`), and at a product site the
# variance model models, its mean from those cheap moments
SiteForm = Literal["fourier", "box", "tent", "cheap", "cheap_model"]
CHEAP_FORMS = ("cheap", "cheap_model")


def helper_form(form: str | None) -> str | None:
    """The rule variant whose helper a site form calls (`cheap_model` calls the cheap one)."""
    return "cheap" if form in CHEAP_FORMS else form


@dataclass(frozen=True)
class RewriteOptions:
    footprint: FootprintModel = "jacobian"
    fract: FractVariant | None = None  # None: the rule table's default variant
    # (site index, form) overriding `fract` at single sites (the error–cost search's per-site
    # choices; None there: the default variant); "cheap" picks the cheap record of whatever
    # rule the site's helper is (fract, floor, step, sign, the pulse train)
    site_fract: tuple[tuple[int, SiteForm | None], ...] = ()
    sigma: float = SIGMA
    covariance: bool = True  # product sites (jacobian footprint only)
    moments: bool = True  # the variance model of fract polynomials (jacobian footprint only)
    patterns: bool = True  # composite patterns before general composition
    selects: bool = True  # φ-merges of conditionals are sites
    table1_only: bool = False  # only the paper's Table 1 rules (the `dorn2015` configuration)
    textures: bool = True  # texture() → textureGrad with the footprint of its coordinate
    gabor: bool = True  # Gabor kernels → their exact Gaussian convolution
    noise: bool = True  # lattice-noise calls → their Gaussian attenuation (one site per call)
    hashes: bool = True  # nothing that feeds a hash is a site
    adhoc: bool = False  # only step sites, as smoothstep over fwidth (the hand-written idiom)
    sampled: bool = False  # residues with no closed form are sites of the sampled rule
    samples: int = DEFAULT_SAMPLES  # a sampled site's default k (2-8; rewrite/sampled.py)
    # motion blur: the time uniform averaged over [t0 − T/2, t0 + T/2] (0: held constant;
    # jacobian footprint only; analysis/time_kernel.py)
    shutter: float = 0.0
    # helpers per moving site, one per equal part of the shutter (1: one Gaussian of the box's
    # variance; more: a mixture nearer the box, at K times the helper's cost)
    shutter_steps: int = DEFAULT_SHUTTER_STEPS

    def __post_init__(self) -> None:
        check_samples(self.samples)
        check_shutter(self.shutter, self.shutter_steps)
        if self.shutter and self.footprint != "jacobian":
            raise ValueError("--shutter needs the jacobian footprint (the time derivative is a "
                             "forward-mode derivative)")
