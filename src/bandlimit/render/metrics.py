"""Image error against a ground truth: the paper's L2 (mean per-pixel RGB distance) and PSNR.

Both images are clamped to [0, 1] first (a display can show nothing else). The L2 of a set
of views is the mean of the per-view values; PSNR pools the squared error over all views and
channels (peak 1). The noise floor is the L2 between two ground truths of different seeds:
no method can be measured as closer to the truth than that.

Coverage. A reference rendered on an object (a sphere, ...) has a fourth channel, the fraction
of its samples that hit the surface (`sampling`). `score` (every measurement's door) counts
only the pixels it covers fully (`coverage_mask`; the per-view functions take the mask): the
background and the silhouette's partly covered pixels are coverage, not shading, and no
shader transformation changes them (docs/measurement.md). A three-channel reference (the
plane) counts every pixel, as before.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


def _rgb(image: np.ndarray) -> np.ndarray:
    image = np.asarray(image, dtype=np.float64)
    if image.ndim != 3 or image.shape[2] < 3:
        raise ValueError(f"expected an (height, width, 3 or 4) image, got shape {image.shape}")
    return np.clip(image[..., :3], 0.0, 1.0)


def nonfinite_pixels(images: Sequence[np.ndarray], channels: int = 3) -> int:
    """Pixels with a NaN or Inf among their first `channels` channels (RGB by default: what the
    metrics read), counted in the raw renders, before the metrics' clamp hides them."""
    return sum(int(np.count_nonzero(~np.isfinite(im[..., :channels]).all(axis=-1)))
               for im in images)


def pixel_error(image: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Per-pixel Euclidean distance of the clamped RGB values, shape (height, width)."""
    a, b = _rgb(image), _rgb(reference)
    if a.shape != b.shape:
        raise ValueError(f"image shapes differ: {a.shape} vs {b.shape}")
    return np.sqrt(np.sum((a - b) ** 2, axis=-1))


class NoCoverage(ValueError):
    """A reference that covers no pixel fully: an object out of frame, or too thin to fill a
    pixel at this resolution; there is nothing to measure."""


def coverage_mask(reference: np.ndarray) -> np.ndarray | None:
    """The pixels that count, (height, width) bool: those `reference` covers fully (all its
    samples hit the surface), or None for a reference without coverage (every pixel)."""
    reference = np.asarray(reference)
    if reference.ndim != 3 or reference.shape[2] < 4:
        return None
    mask = reference[..., 3] >= np.float32(1.0 - 1e-6)
    if not mask.any():
        raise NoCoverage("the reference covers no pixel fully: nothing to measure")
    return np.asarray(mask)


def _counted(errors: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
    return errors if mask is None else errors[mask]


def l2_error(image: np.ndarray, reference: np.ndarray, mask: np.ndarray | None = None) -> float:
    """The paper's error: mean over pixels (`mask`'s, where given) of the RGB distance."""
    return float(np.mean(_counted(pixel_error(image, reference), mask)))


def mean_squared_error(image: np.ndarray, reference: np.ndarray,
                       mask: np.ndarray | None = None) -> float:
    """Mean over pixels (`mask`'s) and channels of the squared difference of clamped values."""
    return float(np.mean(_counted(pixel_error(image, reference), mask) ** 2) / 3.0)


def psnr(mse: float) -> float:
    """Peak signal-to-noise ratio in dB for peak value 1 (infinite for identical images)."""
    return math.inf if mse <= 0.0 else -10.0 * math.log10(mse)


@dataclass(frozen=True)
class Score:
    l2: float
    psnr: float
    per_view_l2: tuple[float, ...]
    per_view_psnr: tuple[float, ...]


def score(images: Sequence[np.ndarray], references: Sequence[np.ndarray]) -> Score:
    """L2 averaged over views and PSNR pooled over views, for images paired with references;
    over the pixels each reference covers fully where it has coverage (`coverage_mask`)."""
    if len(images) != len(references) or not images:
        raise ValueError(f"need one reference per image (got {len(images)} and {len(references)})")
    masks = [coverage_mask(b) for b in references]
    pairs = list(zip(images, references, masks, strict=True))
    l2s = tuple(l2_error(a, b, m) for a, b, m in pairs)
    mses = [mean_squared_error(a, b, m) for a, b, m in pairs]
    return Score(float(np.mean(l2s)), psnr(float(np.mean(mses))), l2s, tuple(psnr(m) for m in mses))


def noise_floor(ground_truth: Sequence[np.ndarray], other_seed: Sequence[np.ndarray]) -> float:
    """The L2 between two ground truths rendered with different seeds, averaged over views."""
    return score(ground_truth, other_seed).l2
