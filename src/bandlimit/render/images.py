"""Images out: PNGs of renders (rows flipped from OpenGL's bottom-up order) and error heat maps.

A render's values are written as they are, clamped and quantized to 8 bits: shaders produce
display values (as on Shadertoy), so no transfer curve is applied. The heat map is a
false-colour image of the per-pixel RGB error (as in the paper's Figure 4), on a fixed scale
so that maps of different methods compare: black (no error) through purple, red, orange to
pale yellow at `vmax` and above.
"""

from __future__ import annotations

import io
import os
import warnings
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

import numpy as np
from PIL import Image

from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.files import read_bounded, write_atomic
from bandlimit.render.metrics import pixel_error

# (position, r, g, b): a dark-to-bright ramp whose luminance rises monotonically.
_HEAT_STOPS = np.array([
    (0.00, 0.00, 0.00, 0.00),
    (0.25, 0.30, 0.05, 0.55),
    (0.50, 0.85, 0.20, 0.30),
    (0.75, 1.00, 0.65, 0.10),
    (1.00, 1.00, 1.00, 0.85),
])
DEFAULT_HEAT_MAX = 0.5  # RGB distance shown as the brightest colour


def to_8bit(image: np.ndarray, bottom_up: bool = True) -> np.ndarray:
    """(height, width, 3) uint8 with row 0 at the top, from a float image (row 0 at the
    bottom when `bottom_up`, OpenGL's readback order)."""
    rgb = np.clip(np.asarray(image, dtype=np.float64)[..., :3], 0.0, 1.0)
    if bottom_up:
        rgb = rgb[::-1]
    return np.ascontiguousarray(np.rint(rgb * 255.0).astype(np.uint8))


def png_bytes(image: np.ndarray, bottom_up: bool = True) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(to_8bit(image, bottom_up), mode="RGB").save(buf, format="PNG")
    return buf.getvalue()


def write_png(path: str | os.PathLike[str], image: np.ndarray, bottom_up: bool = True,
              inputs: Iterable[str | os.PathLike[str]] = ()) -> Path:
    """Write a float RGB image as an 8-bit PNG, atomically and never over one of `inputs`."""
    return write_atomic(path, png_bytes(image, bottom_up), inputs=inputs)


MAX_TEXTURE_SIZE = 4096  # texels per side of a --texture image (GL guarantees at least 1024)
MAX_IMAGE_FILE_BYTES = 64 << 20  # an image file is read whole, so its size is capped too


def read_image_bytes(path: str | os.PathLike[str]) -> bytes:
    """The bytes of an image file, capped (a FIFO or device never blocks or floods the run)."""
    try:
        data = read_bounded(path, MAX_IMAGE_FILE_BYTES)
    except OSError as exc:
        raise BandlimitError([Diagnostic(f"cannot read the image: {exc.strerror or exc}",
                                         path=str(path))]) from None
    if len(data) > MAX_IMAGE_FILE_BYTES:
        raise BandlimitError([Diagnostic(
            f"the image file is larger than {MAX_IMAGE_FILE_BYTES >> 20} MiB", path=str(path))])
    return data


def read_image(path: str | os.PathLike[str]) -> np.ndarray:
    """An image file as (height, width, 4) RGBA uint8, row 0 at the top (a texture's input).
    Its size is checked from the header before any pixel is decoded."""
    data = read_image_bytes(path)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data)) as image:
                if max(image.size) > MAX_TEXTURE_SIZE:
                    raise BandlimitError([Diagnostic(
                        f"the image is {image.size[0]}x{image.size[1]}; textures up to "
                        f"{MAX_TEXTURE_SIZE}x{MAX_TEXTURE_SIZE} are supported",
                        path=str(path), hint="scale the image down")])
                return np.asarray(image.convert("RGBA")).copy()
    except (OSError, ValueError, Image.DecompressionBombError,
            Image.DecompressionBombWarning) as exc:  # UnidentifiedImageError is an OSError
        raise BandlimitError([Diagnostic(f"cannot read the image: {exc}", path=str(path))]) from exc


def heat_colors(values: np.ndarray, vmax: float = DEFAULT_HEAT_MAX) -> np.ndarray:
    """False colours for non-negative values: (..., 3) float in [0, 1], `vmax` and above
    brightest."""
    x = np.clip(np.asarray(values, dtype=np.float64) / vmax, 0.0, 1.0)
    return np.stack([np.interp(x, _HEAT_STOPS[:, 0], _HEAT_STOPS[:, c]) for c in (1, 2, 3)],
                    axis=-1)


def error_heat_map(image: np.ndarray, reference: np.ndarray,
                   vmax: float = DEFAULT_HEAT_MAX) -> np.ndarray:
    """The per-pixel RGB error of `image` against `reference` in false colour (same row order)."""
    return heat_colors(pixel_error(image, reference), vmax)


def write_method_images(directory: str | os.PathLike[str],
                        images: Mapping[str, Sequence[np.ndarray]],
                        reference: str = "ground_truth", vmax: float = DEFAULT_HEAT_MAX,
                        inputs: Iterable[str | os.PathLike[str]] = ()) -> list[Path]:
    """`NAME_viewK.png` for every method and view, and `NAME_error_viewK.png` heat maps of
    each method against `reference` (all images with row 0 at the bottom)."""
    out, inputs = Path(directory), list(inputs)
    written = []
    for name, views in images.items():
        for k, image in enumerate(views):
            written.append(write_png(out / f"{name}_view{k}.png", image, inputs=inputs))
            if name != reference:
                heat = error_heat_map(image, images[reference][k], vmax)
                written.append(write_png(out / f"{name}_error_view{k}.png", heat, inputs=inputs))
    return written
