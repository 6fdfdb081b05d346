"""The search's fitness: the error of the search variant, with one genome's uniforms, against the
cached ground truth (DESIGN §4–5).

The search variant (`CompileOptions(search_variant=True, as_shade=True)`) reads every site's
switch and footprint coefficient from `uniform float bl_site_on[N], bl_site_coef[N]`, so one
compiled program draws every candidate: evaluating one is one centre-sampled render per view,
a readback, and the paper's L2 against the reference images. The references are clamped to
[0, 1] once, and the error is computed in float32 (what the renderer returns) with a float64
mean: this is `metrics.l2_error` without its per-call float64 copies, which cost more than the
render on llvmpipe (`tests/test_tune_objective.py` checks the two agree).

Which coefficients a genome's candidate reads is the compiler's answer, not the search's: the
compile result's `liveness` (`rewrite/liveness.py`) walks the same search variant.

Where sites choose among approximations (the error–cost search, `budget.py`), the form of a
site is compiled in, not a uniform: `ChoiceObjective` keeps one search variant per assignment
of alternatives a genome selects (compiled when first needed) and scores each genome on its own.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from bandlimit.render.metrics import coverage_mask
from bandlimit.render.quad import UniformValue
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import View
from bandlimit.rewrite.bandlimit import SITE_COEF, SITE_ON


def site_uniforms(genome: Sequence[int], coefficients: Mapping[int, float] | None = None
                  ) -> dict[str, UniformValue]:
    """The search variant's uniform values for a genome and per-site coefficients (default 1)."""
    n = max(len(genome), 1)  # the compiler declares at least one element
    on = np.zeros(n, dtype=np.float32)
    on[: len(genome)] = np.asarray(genome, dtype=np.float32) > 0  # any form of the site: on
    coef = np.ones(n, dtype=np.float32)
    for i, c in (coefficients or {}).items():
        coef[i] = c
    return {SITE_ON: on, SITE_COEF: coef}


def clamped(image: np.ndarray) -> np.ndarray:
    """RGB clamped to [0, 1], float32 (the metric never sees anything else)."""
    return np.clip(np.asarray(image, dtype=np.float32)[..., :3], 0.0, 1.0)


def view_error(image: np.ndarray, reference: np.ndarray, mask: np.ndarray | None = None) -> float:
    """The paper's L2 of one view; `reference` already `clamped`; over `mask`'s pixels (the
    reference's full coverage, `metrics.coverage_mask`) where given."""
    d = np.clip(image[..., :3], 0.0, 1.0) - reference
    d *= d
    errors = np.sqrt(d.sum(axis=-1))
    return float(np.mean(errors if mask is None else errors[mask], dtype=np.float64))


@dataclass(frozen=True)
class Evaluation:
    error: float  # mean over views
    per_view: tuple[float, ...]


class Objective:
    """Renders the search variant on a fixed set of views and scores it against references.

    `on_render(seconds)` is called after every evaluation (progress bars, and a hook a test may
    interrupt from). Counts evaluations and the seconds they took.
    """

    def __init__(self, renderer: Renderer, views: Sequence[View], references: Sequence[np.ndarray],
                 on_render: Callable[[float], None] | None = None) -> None:
        if len(views) != len(references) or not views:
            raise ValueError("need one reference image per view")
        self.renderer = renderer
        self.views = tuple(views)
        self.references = tuple(clamped(r) for r in references)
        self.masks = tuple(coverage_mask(r) for r in references)
        self.on_render = on_render
        self.evaluations = 0
        self.seconds = 0.0

    def evaluate(self, genome: Sequence[int], coefficients: Mapping[int, float] | None = None
                 ) -> Evaluation:
        start = time.perf_counter()
        self.renderer.uniforms.update(site_uniforms(genome, coefficients))
        per_view = tuple(view_error(self.renderer.render(v), ref, mask)
                         for v, ref, mask in zip(self.views, self.references, self.masks,
                                                 strict=True))
        elapsed = time.perf_counter() - start
        self.evaluations += 1
        self.seconds += elapsed
        if self.on_render is not None:
            self.on_render(elapsed)
        return Evaluation(float(np.mean(per_view)), per_view)

    def __call__(self, genome: Sequence[int],
                 coefficients: Mapping[int, float] | None = None) -> float:
        return self.evaluate(genome, coefficients).error

    def images(self, genome: Sequence[int], coefficients: Mapping[int, float] | None = None
               ) -> tuple[np.ndarray, ...]:
        """The rendered views of one candidate (for figures and checks)."""
        self.renderer.uniforms.update(site_uniforms(genome, coefficients))
        return tuple(self.renderer.render(v) for v in self.views)

    @property
    def per_second(self) -> float:
        return self.evaluations / self.seconds if self.seconds > 0 else 0.0


Assignment = tuple[tuple[int, int], ...]  # (site, gene ≥ 2): the alternatives a genome selects


def alternatives_of(genome: Sequence[int]) -> Assignment:
    return tuple((i, int(g)) for i, g in enumerate(genome) if g >= 2)


class ChoiceObjective:
    """An `Objective` per assignment of alternatives (`objective(assignment)` makes one, over
    the search variant compiled with it); a genome is scored by its own. Without alternatives
    every genome is scored by the one objective of the empty assignment."""

    def __init__(self, objective: Callable[[Assignment], Objective]) -> None:
        self.make = objective
        self.by_assignment: dict[Assignment, Objective] = {}

    def of(self, genome: Sequence[int]) -> Objective:
        key = alternatives_of(genome)
        if key not in self.by_assignment:
            self.by_assignment[key] = self.make(key)
        return self.by_assignment[key]

    def __call__(self, genome: Sequence[int],
                 coefficients: Mapping[int, float] | None = None) -> float:
        return self.of(genome)(genome, coefficients)

    @property
    def evaluations(self) -> int:
        return sum(o.evaluations for o in self.by_assignment.values())

    @property
    def seconds(self) -> float:
        return sum(o.seconds for o in self.by_assignment.values())

    @property
    def per_second(self) -> float:
        seconds = self.seconds
        return self.evaluations / seconds if seconds > 0 else 0.0
