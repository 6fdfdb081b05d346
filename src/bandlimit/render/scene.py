"""The evaluation scene: an infinite textured plane z = 0 seen from a tilted pinhole camera.

This is the one definition of the views every render, cache key and metric uses (DESIGN §4).
The camera looks at the plane from `height` above it, pitched `pitch_deg` below the horizon,
with a vertical field of view `fov_deg`; `yaw_deg` rotates it about the plane normal. The
plane coordinate is `p = P.xy` of the ray–plane intersection `P`.

Screen positions `s` are window coordinates as in `gl_FragCoord` (pixel centres at k + 0.5,
y up). The ray through `s` is `d(s) = dir0 + s.x·dirdx + s.y·dirdy`, affine in `s`, so
`p(s)` is a planar projective map and its Jacobian has a closed form:
with `t = -eye.z / d.z`, `∂P/∂s_i = t·(∂d/∂s_i − (∂d_z/∂s_i / d_z)·d)`.

The defaults put the horizon 8 pixels above the top edge of a 256² image: for a pattern of
period 1 in `p` the bottom row is magnified (≥ 8 pixels per period) and the top row extremely
minified (≥ 50 periods per pixel), in every view (`tests/test_render_scene.py` measures it).

Other geometries (`GEOMETRIES`: a sphere, a one-sheet hyperboloid and a torus, whose
intersections and attributes are `render/geometry.py`'s GLSL) are seen from an *orbit* camera:
a view's `geometry` names the surface, and then `height` is the eye's distance from the
object's centre (the origin), `pitch_deg` its elevation above the z = 0 plane and `yaw_deg`
its azimuth; the camera looks at the centre (`origin` is unused). `scene_for(geometry)` gives
each geometry's ten views, `training_scene(geometry)` the ten other views `tune` fits on
(the bench and `eval` score on `scene_for`'s, held out). A plane view's key is what it was
before geometries existed, so the plane's cached ground truths stay valid.

A triangle mesh is a geometry named by its OBJ file's path (`is_mesh`: the name ends in
`.obj`; `render/mesh.py` reads and rasterises it). It is drawn centred at the origin and
scaled to a unit bounding sphere, so it gets the orbit views of the unit sphere; its view key
holds the SHA-256 of the file's bytes (and `MESH_VERSION`) instead of the path: an edited
file is another geometry, a moved one is not.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import os
from dataclasses import asdict, dataclass
from typing import Literal

import numpy as np

from bandlimit.defaults import RESOLUTION

SCENE_VERSION = 1  # bump when the meaning of any field changes: it is part of every cache key
MESH_VERSION = 1  # bump when reading or normalising a mesh (`render/mesh.py`) changes its pixels

ViewSet = Literal["train", "validation", "all"]
# A geometry: one of the analytic GEOMETRIES, or the path of an OBJ mesh (`is_mesh`).
GeometryName = str
GEOMETRIES: tuple[GeometryName, ...] = ("plane", "sphere", "hyperboloid", "torus")


def is_mesh(geometry: str) -> bool:
    """Whether `geometry` names a triangle mesh (an OBJ file) rather than an analytic surface."""
    return geometry.lower().endswith(".obj")


@functools.lru_cache(maxsize=64)
def _file_digest(path: str, mtime_ns: int, size: int) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def mesh_digest(path: str) -> str:
    """SHA-256 of a mesh file's bytes (read again only when its time or size changes)."""
    st = os.stat(path)
    return _file_digest(os.path.realpath(path), st.st_mtime_ns, st.st_size)


@dataclass(frozen=True)
class Camera:
    """World-space ray generator for one view at one resolution (float64)."""

    eye: tuple[float, float, float]
    dir0: tuple[float, float, float]  # the ray direction at window position (0, 0)
    dirdx: tuple[float, float, float]  # its change per pixel to the right
    dirdy: tuple[float, float, float]  # its change per pixel upwards


@dataclass(frozen=True)
class View:
    yaw_deg: float
    height: float
    pitch_deg: float = 21.14
    fov_deg: float = 40.0
    origin: tuple[float, float] = (0.3125, 0.1875)  # off the lattice, so no view is symmetric
    geometry: GeometryName = "plane"

    def __post_init__(self) -> None:
        if self.geometry not in GEOMETRIES and not is_mesh(self.geometry):
            raise ValueError(f"unknown geometry {self.geometry!r} "
                             f"({', '.join(GEOMETRIES)} or a FILE.obj)")

    def key(self) -> str:
        """A stable text key: every field, the scene version; part of every cache key. The
        plane's keys leave `geometry` out: they are the keys from before it existed."""
        fields = {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items()}
        if self.geometry == "plane":
            del fields["geometry"]
        elif is_mesh(self.geometry):  # the mesh's content, not where it lies
            fields["geometry"] = f"mesh:{MESH_VERSION}:{mesh_digest(self.geometry)}"
        return json.dumps({"scene_version": SCENE_VERSION, **fields}, sort_keys=True)

    def camera(self, width: int, height: int) -> Camera:
        if self.geometry != "plane":
            return self._orbit_camera(width, height)
        yaw, pitch = math.radians(self.yaw_deg), math.radians(self.pitch_deg)
        tan_half = math.tan(math.radians(self.fov_deg) / 2)
        forward = np.array([math.cos(pitch) * math.cos(yaw), math.cos(pitch) * math.sin(yaw),
                            -math.sin(pitch)])
        right = np.array([math.sin(yaw), -math.cos(yaw), 0.0])
        up = np.cross(right, forward)
        aspect = width / height
        dir0 = forward - tan_half * aspect * right - tan_half * up
        dirdx = right * (2 * tan_half * aspect / width)
        dirdy = up * (2 * tan_half / height)
        eye = (self.origin[0], self.origin[1], self.height)
        return Camera(eye, tuple(dir0), tuple(dirdx), tuple(dirdy))

    def _orbit_camera(self, width: int, height: int) -> Camera:
        """An eye `height` from the origin at azimuth yaw and elevation pitch, looking at it."""
        yaw, pitch = math.radians(self.yaw_deg), math.radians(self.pitch_deg)
        tan_half = math.tan(math.radians(self.fov_deg) / 2)
        outward = np.array([math.cos(pitch) * math.cos(yaw), math.cos(pitch) * math.sin(yaw),
                            math.sin(pitch)])
        forward = -outward
        right = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
        up = np.cross(right, forward)
        aspect = width / height
        dir0 = forward - tan_half * aspect * right - tan_half * up
        dirdx = right * (2 * tan_half * aspect / width)
        dirdy = up * (2 * tan_half / height)
        return Camera(tuple(self.height * outward), tuple(dir0), tuple(dirdx), tuple(dirdy))

    def horizon_margin(self, width: int, height: int) -> float:
        """Pixels between the image's top edge and the horizon (samples must stay below it)."""
        cam = self.camera(width, height)
        # d_z(s) = dir0.z + s.y·dirdy.z (dirdx.z = 0: the camera has no roll)
        return -cam.dir0[2] / cam.dirdy[2] - height

    def plane_points(self, sx: np.ndarray, sy: np.ndarray, width: int, height: int) -> np.ndarray:
        """p at window positions (sx, sy): shape (..., 2), float64."""
        return self._intersect(sx, sy, width, height)[0]

    def jacobian(self, sx: np.ndarray, sy: np.ndarray, width: int, height: int) -> np.ndarray:
        """∂p/∂s at window positions: shape (..., 2, 2), [..., :, 0] = dpdx, [..., :, 1] = dpdy."""
        _, t, d, cam = self._intersect(sx, sy, width, height)
        cols = []
        for dd in (np.asarray(cam.dirdx), np.asarray(cam.dirdy)):
            dP = t[..., None] * (dd - (dd[2] / d[..., 2])[..., None] * d)
            cols.append(dP[..., :2])
        return np.stack(cols, axis=-1)

    def _intersect(self, sx: np.ndarray, sy: np.ndarray, width: int, height: int
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, Camera]:
        cam = self.camera(width, height)
        sx, sy = np.asarray(sx, dtype=np.float64), np.asarray(sy, dtype=np.float64)
        d = (np.asarray(cam.dir0) + sx[..., None] * np.asarray(cam.dirdx)
             + sy[..., None] * np.asarray(cam.dirdy))
        if np.any(d[..., 2] >= 0):
            raise ValueError("a ray misses the plane (above the horizon)")
        t = -cam.eye[2] / d[..., 2]
        P = np.asarray(cam.eye) + t[..., None] * d
        return P[..., :2], t, d, cam


def pixel_centres(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Window coordinates of every pixel centre, shape (height, width), row 0 at the bottom."""
    return np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)


def footprint(view: View, width: int, height: int) -> np.ndarray:
    """Per-pixel spacing in p along the footprint's major axis (largest singular value of ∂p/∂s).

    For a pattern of period 1, `1 / footprint` is pixels per period and `footprint` is
    periods per pixel; rotation about the normal leaves it unchanged.
    """
    sx, sy = pixel_centres(width, height)
    return np.linalg.svd(view.jacobian(sx, sy, width, height), compute_uv=False)[..., 0]


@dataclass(frozen=True)
class Scene:
    """Five training and five validation views; validation uses other yaws and another height."""

    train: tuple[View, ...]
    validation: tuple[View, ...]
    resolution: int = RESOLUTION

    def views(self, which: ViewSet = "train") -> tuple[View, ...]:
        if which == "train":
            return self.train
        if which == "validation":
            return self.validation
        if which == "all":
            return self.train + self.validation
        raise ValueError(f"unknown view set {which!r} (train, validation or all)")

    def key(self) -> str:
        text = json.dumps([v.key() for v in self.train + self.validation] + [self.resolution])
        return hashlib.sha256(text.encode()).hexdigest()[:16]


# Yaws 72° apart cover the checkerboard's 90° symmetry at 18° steps (10, 82, 64, 46, 28 mod 90);
# the validation yaws sit half-way between them (19, 1, 73, 55, 37 mod 90), 4 units lower.
SCENE = Scene(
    train=tuple(View(yaw_deg=10.0 + 72.0 * k, height=16.0) for k in range(5)),
    validation=tuple(View(yaw_deg=19.0 + 72.0 * k, height=12.0) for k in range(5)),
)


# Orbit views per object: (distance, elevation) of the training and the validation views. The
# distances frame the object with a margin (its bounding sphere fills about 90% of the image's
# height); validation looks from higher up and a little further away, at the in-between yaws.
_ORBITS: dict[GeometryName, tuple[tuple[float, float], tuple[float, float]]] = {
    "sphere": ((3.4, 20.0), (3.8, 40.0)),
    "hyperboloid": ((6.0, 20.0), (6.4, 35.0)),
    "torus": ((4.6, 35.0), (5.0, 50.0)),
}


# What `tune` fits on (issue 14, item 6): views that vary the tilt and the height (or, on an
# object, the elevation and the distance) as well as the yaw, and share no view with
# `scene_for`'s, so that the bench's and `eval`'s views are never used in training and score
# the tuned output held out. Fitting on `SCENE`'s five yaws at one height and pitch overfit it:
# tuned coefficients that helped there made other scenes worse than the untuned compile.
# Each entry: (height or distance factor, pitch or elevation in degrees) of view k, yaw
# 5 + 72k for training and 41 + 72k for the validation guard. Pitches stay ≥ 21.14° (the plane's
# default, the horizon just above the image), so no view shows sky.
_PLANE_TRAINING = ((16.0, 21.14), (8.0, 32.0), (28.0, 23.0), (5.0, 50.0), (12.0, 38.0))
_PLANE_GUARD = ((12.0, 21.14), (20.0, 27.0), (7.0, 40.0), (36.0, 22.0), (10.0, 60.0))
_ORBIT_TRAINING = ((1.0, 5.0), (1.2, 20.0), (0.95, 35.0), (1.1, 50.0), (1.3, 65.0))
_ORBIT_GUARD = ((1.15, 12.0), (1.0, 28.0), (1.25, 42.0), (0.95, 58.0), (1.05, 0.0))


def training_scene(geometry: GeometryName = "plane") -> Scene:
    """The views `tune` trains on and guards with (its `train` and `validation`): other
    yaws, tilts and heights than `scene_for(geometry)`'s, which stay held out."""
    if geometry == "plane":
        def plane(yaw0: float, rows: tuple[tuple[float, float], ...]) -> tuple[View, ...]:
            return tuple(View(yaw_deg=yaw0 + 72.0 * k, height=h, pitch_deg=e)
                         for k, (h, e) in enumerate(rows))
        return Scene(train=plane(5.0, _PLANE_TRAINING), validation=plane(41.0, _PLANE_GUARD))
    if geometry not in _ORBITS and not is_mesh(geometry):
        raise ValueError(f"unknown geometry {geometry!r} ({', '.join(GEOMETRIES)} or a FILE.obj)")
    (train_d, _), (val_d, _) = _ORBITS["sphere" if is_mesh(geometry) else geometry]

    def orbit(yaw0: float, d: float, rows: tuple[tuple[float, float], ...]) -> tuple[View, ...]:
        return tuple(View(yaw_deg=yaw0 + 72.0 * k, height=d * f, pitch_deg=e, geometry=geometry)
                     for k, (f, e) in enumerate(rows))
    return Scene(train=orbit(5.0, train_d, _ORBIT_TRAINING),
                 validation=orbit(41.0, val_d, _ORBIT_GUARD))


def scene_for(geometry: GeometryName = "plane") -> Scene:
    """The ten views of `geometry`: `SCENE` for the plane, orbit views for the objects (a
    mesh, scaled to a unit bounding sphere, gets the sphere's)."""
    if geometry == "plane":
        return SCENE
    if geometry not in _ORBITS and not is_mesh(geometry):
        raise ValueError(f"unknown geometry {geometry!r} ({', '.join(GEOMETRIES)} or a FILE.obj)")
    (train_d, train_e), (val_d, val_e) = _ORBITS["sphere" if is_mesh(geometry) else geometry]
    return Scene(
        train=tuple(View(yaw_deg=10.0 + 72.0 * k, height=train_d, pitch_deg=train_e,
                         geometry=geometry) for k in range(5)),
        validation=tuple(View(yaw_deg=19.0 + 72.0 * k, height=val_d, pitch_deg=val_e,
                              geometry=geometry) for k in range(5)))
