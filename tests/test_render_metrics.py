"""Metrics on hand-computable images; PNG row order; heat-map colours."""

from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from bandlimit.render.images import (
    DEFAULT_HEAT_MAX, error_heat_map, heat_colors, png_bytes, write_method_images, write_png,
)
from bandlimit.render.metrics import (
    l2_error, mean_squared_error, noise_floor, nonfinite_pixels, pixel_error, psnr, score,
)


def _flat(value: tuple[float, float, float], h: int = 4, w: int = 6) -> np.ndarray:
    return np.broadcast_to(np.asarray(value, dtype=np.float32), (h, w, 3)).copy()


def test_black_against_white_is_sqrt3_and_0_db() -> None:
    black, white = _flat((0, 0, 0)), _flat((1, 1, 1))
    assert l2_error(black, white) == pytest.approx(math.sqrt(3))
    assert mean_squared_error(black, white) == pytest.approx(1.0)
    assert psnr(mean_squared_error(black, white)) == pytest.approx(0.0)
    assert psnr(0.0) == math.inf


def test_half_the_pixels_off_by_a_vector_of_length_half() -> None:
    ref = _flat((0.5, 0.5, 0.5))
    img = ref.copy()
    img[:2] += np.array([0.3, 0.4, 0.0], dtype=np.float32)  # |(0.3, 0.4, 0)| = 0.5
    assert l2_error(img, ref) == pytest.approx(0.25, abs=1e-6)
    assert mean_squared_error(img, ref) == pytest.approx(0.5 * 0.25 / 3, abs=1e-7)
    assert psnr(0.01) == pytest.approx(20.0)


def test_values_are_clamped_before_comparing() -> None:
    over, one = _flat((3.0, -2.0, 1.0)), _flat((1.0, 0.0, 1.0))
    assert l2_error(over, one) == 0.0
    assert pixel_error(_flat((2.0, 0.5, 0.5)), _flat((0.0, 0.5, 0.5)))[0, 0] == pytest.approx(1.0)
    rgba = np.concatenate([_flat((1, 1, 1)), np.zeros((4, 6, 1), np.float32)], -1)
    assert l2_error(rgba, _flat((1, 1, 1))) == 0.0  # alpha is ignored


def test_score_averages_l2_over_views_and_pools_psnr() -> None:
    ref = [_flat((0, 0, 0)), _flat((0, 0, 0))]
    imgs = [_flat((0, 0, 0)), _flat((1, 1, 1))]
    s = score(imgs, ref)
    assert s.per_view_l2 == (0.0, pytest.approx(math.sqrt(3)))
    assert s.l2 == pytest.approx(math.sqrt(3) / 2)
    assert s.psnr == pytest.approx(-10 * math.log10(0.5))  # mean MSE 0.5 over both views
    assert s.per_view_psnr[0] == math.inf
    assert noise_floor(imgs, ref) == s.l2
    with pytest.raises(ValueError):
        score(imgs, ref[:1])
    with pytest.raises(ValueError):
        l2_error(_flat((0, 0, 0), 4, 6), _flat((0, 0, 0), 4, 5))


def test_png_flips_opengl_rows_and_quantizes() -> None:
    img = np.zeros((2, 3, 3), dtype=np.float32)
    img[0] = (1.0, 0.0, 0.0)  # OpenGL row 0: the bottom of the picture
    img[1, 0] = (0.5, 0.5, 0.5)
    decoded = np.asarray(Image.open(io.BytesIO(png_bytes(img))))
    assert decoded.shape == (2, 3, 3)
    assert tuple(decoded[1, 0]) == (255, 0, 0)  # the bottom row of the PNG
    assert tuple(decoded[0, 0]) == (128, 128, 128)


def test_write_png_refuses_its_input(tmp_path: Path) -> None:
    from bandlimit.diagnostics import BandlimitError

    target = tmp_path / "x.png"
    write_png(target, _flat((0, 0, 0)))
    with pytest.raises(BandlimitError):
        write_png(target, _flat((1, 1, 1)), inputs=[target])


def test_heat_map_runs_dark_to_bright_and_saturates() -> None:
    x = np.linspace(0.0, DEFAULT_HEAT_MAX, 50)
    colours = heat_colors(x)
    luminance = colours @ np.array([0.2126, 0.7152, 0.0722])
    assert np.all(np.diff(luminance) > 0)
    assert np.array_equal(colours[0], (0.0, 0.0, 0.0))
    assert np.allclose(heat_colors(np.array([10.0]))[0], colours[-1])
    heat = error_heat_map(_flat((0, 0, 0)), _flat((1, 1, 1)))
    assert heat.shape == (4, 6, 3) and np.allclose(heat, colours[-1])


def test_method_images_and_error_maps_are_written(tmp_path: Path) -> None:
    images = {"ground_truth": (_flat((0, 0, 0)),), "1spp": (_flat((1, 1, 1)),)}
    written = write_method_images(tmp_path, images)
    assert sorted(p.name for p in written) == ["1spp_error_view0.png", "1spp_view0.png",
                                               "ground_truth_view0.png"]


def test_nonfinite_pixels_counts_pixels_not_channels_and_reads_rgb_by_default() -> None:
    image = np.zeros((2, 3, 4), dtype=np.float32)
    image[0, 0, 0] = np.nan
    image[0, 0, 1] = np.inf  # the same pixel: counted once
    image[1, 2, 2] = -np.inf
    image[1, 1, 3] = np.nan  # alpha only
    assert nonfinite_pixels([image]) == 2
    assert nonfinite_pixels([image, image], channels=4) == 6
