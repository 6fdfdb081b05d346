"""The per-shader figure, like the paper's Figure 6: ground truth, 1 spp, 16 spp and ours
(tuned) of the first training view, each method's per-pixel error heat map beneath it (the
fixed scale of `render.images`, black = 0 to pale yellow = 0.5), labelled."""

from __future__ import annotations

import io
from collections.abc import Mapping
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from bandlimit.files import write_atomic
from bandlimit.render.images import error_heat_map, to_8bit

LABELS = {"ground_truth": "ground truth", "1spp": "1 spp", "16spp": "16 spp", "ours_tune": "ours"}
LABEL_HEIGHT = 14


def figure_image(name: str, truth: np.ndarray, methods: Mapping[str, np.ndarray]) -> Image.Image:
    """The figure as an RGB image: renders on top, heat maps below (rows bottom-up inputs)."""
    h, w = truth.shape[:2]
    columns = [("ground_truth", truth, None)] + [(m, img, error_heat_map(img, truth))
                                                 for m, img in methods.items()]
    sheet = Image.new("RGB", (w * len(columns), 2 * h + 2 * LABEL_HEIGHT), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for i, (method, image, heat) in enumerate(columns):
        sheet.paste(Image.fromarray(to_8bit(image), mode="RGB"), (i * w, LABEL_HEIGHT))
        draw.text((i * w + 3, 1), LABELS.get(method, method), fill=(0, 0, 0))
        if heat is not None:
            sheet.paste(Image.fromarray(to_8bit(heat), mode="RGB"), (i * w, h + 2 * LABEL_HEIGHT))
            draw.text((i * w + 3, h + LABEL_HEIGHT + 1), "error", fill=(0, 0, 0))
    draw.text((3, h + LABEL_HEIGHT + 1), name, fill=(0, 0, 0))
    return sheet


def write_figure(path: Path, name: str, truth: np.ndarray,
                 methods: Mapping[str, np.ndarray]) -> Path:
    buf = io.BytesIO()
    figure_image(name, truth, methods).save(buf, format="PNG")
    return write_atomic(path, buf.getvalue())
