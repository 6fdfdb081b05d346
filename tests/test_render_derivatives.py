"""Hardware dFdx/dFdy of the wrapper's p against its analytic dpdx/dpdy (and numpy's)."""

from __future__ import annotations

import numpy as np
import pytest

from bandlimit.render.derivatives import derivative_images
from bandlimit.render.scene import SCENE, View, pixel_centres

ALL = SCENE.views("all")
N = 256


def _relative(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.linalg.norm(a - b, axis=-1) / np.linalg.norm(b, axis=-1)


@pytest.mark.parametrize("view", ALL, ids=lambda v: f"yaw{v.yaw_deg:g}h{v.height:g}")
def test_hardware_and_analytic_derivatives_agree_to_1e3(view: View) -> None:
    # A quarter-pixel hardware difference: its truncation error (≤ 2e-4 here) stays below the
    # tolerance even at the top rows, where a one-pixel difference is off by 3e-3.
    hardware, analytic = derivative_images(view, N, N, step=0.25)
    assert np.all(np.isfinite(hardware))
    rel_x = _relative(hardware[..., :2], analytic[..., :2])
    rel_y = _relative(hardware[..., 2:], analytic[..., 2:])
    assert rel_x.max() <= 1e-3 and rel_y.max() <= 1e-3


def test_plain_dfdy_is_the_one_pixel_secant_of_the_projective_map() -> None:
    # Along a column p = a + b/u (u: distance to the horizon in pixels), so a one-pixel
    # difference at midpoint distance u is the derivative times u²/(u² − 1/4), exactly.
    view = SCENE.train[3]
    hardware, analytic = derivative_images(view, N, N, step=1.0)
    _, sy = pixel_centres(N, N)
    u = N + view.horizon_margin(N, N) - (np.floor(sy / 2) * 2 + 1)
    excess = np.linalg.norm(hardware[..., 2:], axis=-1) / np.linalg.norm(analytic[..., 2:], axis=-1) - 1
    predicted = 1.0 / (4 * u * u - 1)
    np.testing.assert_allclose(excess, predicted, atol=1e-4)
    assert predicted.max() > 1e-3  # why the agreement test above shortens the hardware step
    far = predicted < 5e-4  # where the secant is itself within 5e-4 of the derivative
    assert _relative(hardware, analytic)[far].max() <= 1e-3
    # dFdx runs along a row, where p is affine in s: exact up to float32 rounding
    assert _relative(hardware[..., :2], analytic[..., :2]).max() <= 2e-4


def test_gpu_jacobian_matches_the_float64_scene() -> None:
    view = SCENE.validation[0]
    _, analytic = derivative_images(view, N, N)
    sx, sy = pixel_centres(N, N)
    mx, my = np.floor(sx / 2) * 2 + 1, np.floor(sy / 2) * 2 + 1
    expected = np.concatenate([view.jacobian(mx, sy, N, N)[..., :, 0],
                               view.jacobian(sx, my, N, N)[..., :, 1]], axis=-1)
    assert _relative(analytic, expected).max() <= 1e-5
