"""The evaluation scene: magnification bounds, no sky, stable keys, the analytic Jacobian."""

from __future__ import annotations

import numpy as np
import pytest

from bandlimit.render.sampling import Sampling, sample_table
from bandlimit.render.scene import GEOMETRIES, SCENE, View, footprint, pixel_centres, scene_for, training_scene

ALL = SCENE.views("all")


def test_ten_views_five_train_five_validation_at_another_height() -> None:
    assert len(SCENE.train) == len(SCENE.validation) == 5
    assert len({v.yaw_deg % 360 for v in ALL}) == 10
    assert {v.height for v in SCENE.train}.isdisjoint({v.height for v in SCENE.validation})
    assert len({v.height for v in SCENE.validation}) == 1


@pytest.mark.parametrize("view", ALL, ids=lambda v: f"yaw{v.yaw_deg:g}h{v.height:g}")
def test_magnification_spans_8_pixels_per_period_to_50_periods_per_pixel(view: View) -> None:
    f = footprint(view, 256, 256)  # p units per pixel along the footprint's major axis
    assert 1.0 / f[0].max() >= 8.0, "bottom row: at least 8 pixels per period everywhere"
    assert f[-1].min() >= 50.0, "top row: at least 50 periods per pixel everywhere"
    assert np.all(np.diff(f.mean(axis=1)) > 0), "minification grows towards the top"


@pytest.mark.parametrize("view", ALL, ids=lambda v: f"yaw{v.yaw_deg:g}h{v.height:g}")
def test_plane_fills_the_image_and_no_ground_truth_sample_sees_the_sky(view: View) -> None:
    margin = view.horizon_margin(256, 256)
    assert margin > 0
    sx, sy = np.meshgrid([0.0, 128.0, 256.0], [0.0, 256.0])
    assert np.all(np.isfinite(view.plane_points(sx, sy, 256, 256)))  # corners hit the plane
    for seed in (1, 2):  # evaluate's two ground-truth seeds: every offset stays below the horizon
        table = sample_table(Sampling("gaussian", 2048, seed))
        assert np.hypot(table[..., 0], table[..., 1]).max() < margin + 0.5


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_tune_trains_on_varied_views_none_of_which_the_bench_scores(geometry: str) -> None:
    training, held_out = training_scene(geometry), scene_for(geometry)  # type: ignore[arg-type]
    assert len(training.train) == len(training.validation) == 5
    mine = {v.key() for v in training.views("all")}
    assert len(mine) == 10 and mine.isdisjoint(v.key() for v in held_out.views("all"))
    for views in (training.train, training.validation):  # tilt and height vary within each set
        assert len({v.pitch_deg for v in views}) >= 4 and len({v.height for v in views}) == 5
    assert all(v.geometry == geometry for v in training.views("all"))


@pytest.mark.parametrize("view", training_scene().views("all"),
                         ids=lambda v: f"yaw{v.yaw_deg:g}h{v.height:g}p{v.pitch_deg:g}")
def test_no_training_view_of_the_plane_sees_the_sky(view: View) -> None:
    assert view.horizon_margin(256, 256) > 0


def test_rays_above_the_horizon_are_rejected() -> None:
    view = SCENE.train[0]
    with pytest.raises(ValueError, match="horizon"):
        view.plane_points(np.array([128.0]), np.array([256.0 + view.horizon_margin(256, 256) + 1]),
                          256, 256)


def test_keys_are_stable_and_distinguish_views() -> None:
    assert SCENE.train[0].key() == View(yaw_deg=10.0, height=16.0).key()
    assert len({v.key() for v in ALL}) == 10
    assert View(10.0, 16.0, fov_deg=41.0).key() != View(10.0, 16.0).key()
    assert SCENE.key() == SCENE.key() and len(SCENE.key()) == 16


def test_jacobian_matches_central_differences_of_the_intersection() -> None:
    view, h = SCENE.validation[2], 1e-4
    sx, sy = pixel_centres(256, 256)
    sx, sy = sx[::17, ::13], sy[::17, ::13]
    jac = view.jacobian(sx, sy, 256, 256)
    for axis, (dx, dy) in enumerate(((h, 0.0), (0.0, h))):
        diff = (view.plane_points(sx + dx, sy + dy, 256, 256)
                - view.plane_points(sx - dx, sy - dy, 256, 256)) / (2 * h)
        np.testing.assert_allclose(jac[..., :, axis], diff, rtol=1e-6, atol=1e-9)


def test_yaw_rotates_the_plane_coordinates_about_the_eye() -> None:
    a, b = View(10.0, 16.0), View(100.0, 16.0)
    sx, sy = pixel_centres(32, 32)
    pa = a.plane_points(sx, sy, 32, 32) - a.origin
    pb = b.plane_points(sx, sy, 32, 32) - b.origin
    rot = np.array([[0.0, -1.0], [1.0, 0.0]])  # +90° about the normal
    np.testing.assert_allclose(pb, pa @ rot.T, atol=1e-9)
