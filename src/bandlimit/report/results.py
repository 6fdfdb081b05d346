"""Result directories: what `eval --results`, `tune` and `bench` write, and `report` reads.

A *result directory* holds one evaluated shader:

    results.json       the measurements (format below)
    original.glsl      the original in shade form (`shade(vec2 p)`), as evaluated
    bandlimited.glsl   the candidate (`shade_bl(p, dpdx, dpdy)`), when there is one
    images/NAME_viewK.png, images/NAME_error_viewK.png
                       every shown method's image of view K and its error heat map against
                       the ground truth (`render.images.write_method_images`)

`results.json` is `measurement_record` (`format`, `shader` (a name), device, resolution,
gt_spp, noise_floor, views, clock, harness_ms, methods: name → {l2, psnr, ms}, `per_view_l2`:
name → one L2 per view, `timing_resolution`: the width and height the frames were timed at)
plus `curve` (the supersampling counts of the error-versus-time plot, each a method: 1 is
`1spp`, the pixel centre; k > 1 is `{k}spp`, k Gaussian samples), `images` (method → its
images, paths relative to the directory), `error_images` (the same for heat maps) and `meta`
(whatever the writer adds, e.g. a search's settings). This module is the one place that writes
and reads the format; `eval --json` prints `measurement_record` alone. A directory of several
shaders (a benchmark) holds one result directory per shader: `load_results` accepts either.
"""

from __future__ import annotations

import io
import json
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image, UnidentifiedImageError

from bandlimit.defaults import GROUND_TRUTH_SPP, RESOLUTION, TIMING_FRAMES, TIMING_RESOLUTION
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.files import read_bounded, write_atomic
from bandlimit.render.evaluate import CANDIDATE, EvalResult, evaluate
from bandlimit.render.groundtruth import GroundTruthCache
from bandlimit.render.images import read_image_bytes, write_method_images
from bandlimit.render.quad import UniformValue
from bandlimit.render.scene import SCENE, Scene, ViewSet

FORMAT = 1
RESULTS_FILE = "results.json"
CURVE_SPP = (1, 2, 4, 8, 16, 32, 64)
GROUND_TRUTH = "ground_truth"
OURS = CANDIDATE
# The methods whose images a result directory keeps (the curve's other counts are numbers only).
SHOWN = (GROUND_TRUTH, "1spp", "16spp", "16spp_stratified", OURS)


@dataclass(frozen=True)
class MethodRecord:
    name: str
    l2: float
    psnr: float | None  # None: identical to the ground truth
    ms: float
    per_view_l2: tuple[float, ...]
    images: tuple[Path, ...]  # absolute paths, one per view (empty when not kept)
    error_images: tuple[Path, ...]


@dataclass(frozen=True)
class ShaderResults:
    """One result directory, read back."""

    name: str
    directory: Path
    device: str
    resolution: int
    gt_spp: int
    noise_floor: float
    views: str
    clock: str
    harness_ms: float
    methods: Mapping[str, MethodRecord]
    curve: tuple[int, ...]
    ground_truth_images: tuple[Path, ...]
    original_source: str
    candidate_source: str | None
    timing_resolution: int  # the frames were timed at this width and height
    meta: Mapping[str, Any] = field(default_factory=dict)

    def curve_method(self, spp: int) -> str:
        return "1spp" if spp == 1 else f"{spp}spp"


def write_results(original: str, candidate: str | None, out_dir: str | os.PathLike[str], *,
                  name: str, curve: Sequence[int] = CURVE_SPP, views: ViewSet = "train",
                  resolution: int = RESOLUTION, gt_spp: int = GROUND_TRUTH_SPP,
                  frames: int = TIMING_FRAMES, timing_resolution: int | None = TIMING_RESOLUTION,
                  uniforms: Mapping[str, UniformValue] | None = None,
                  textures: Mapping[str, np.ndarray] | None = None,
                  cache: GroundTruthCache | None = None, progress: bool = True,
                  meta: Mapping[str, Any] | None = None,
                  inputs: Sequence[str | os.PathLike[str]] = (),
                  scene: Scene = SCENE, shutter: float = 0.0) -> EvalResult:
    """Evaluate `original` (shade form) and `candidate` (compiled, or None) with the
    supersampling `curve`, and write a result directory at `out_dir`; returns the evaluation.

    Nothing is written over one of `inputs` (the user's shader files)."""
    if any(k < 1 for k in curve):
        raise ValueError(f"supersampling counts must be positive, not {list(curve)}")
    result = evaluate(original, candidate, views=views, resolution=resolution, gt_spp=gt_spp,
                      uniforms=uniforms, textures=textures, frames=frames, cache=cache,
                      keep_images=True, progress=progress, timing_resolution=timing_resolution,
                      supersampling=curve, scene=scene, shutter=shutter)
    out = Path(out_dir)
    shown = {k: v for k, v in result.images.items() if k in SHOWN}
    write_method_images(out / "images", shown, reference=GROUND_TRUTH, inputs=inputs)
    # the names write_method_images gives: NAME_viewK.png, NAME_error_viewK.png
    images = {k: [f"images/{k}_view{i}.png" for i in range(len(v))] for k, v in shown.items()}
    errors = {k: [f"images/{k}_error_view{i}.png" for i in range(len(v))]
              for k, v in shown.items() if k != GROUND_TRUTH}
    write_atomic(out / "original.glsl", original, inputs=inputs)
    if candidate is not None:
        write_atomic(out / "bandlimited.glsl", candidate, inputs=inputs)
    data = {**measurement_record(result, name), "curve": sorted(set(curve)), "images": images,
            "error_images": errors, "meta": dict(meta or {})}
    write_atomic(out / RESULTS_FILE, json.dumps(data, indent=1) + "\n", inputs=inputs)
    return result


NONFINITE_REASON = ("null: the measurement is NaN or infinite (the shader's output or its ground "
                    "truth holds non-finite pixels); JSON has no such numbers")


def measurement_record(result: EvalResult, name: str) -> dict[str, Any]:
    """The measurements of one evaluation as results.json holds them. JSON has no infinity
    or NaN: an exact PSNR is null, and any other non-finite number is null with its field
    named in `nonfinite` and the reason in `nonfinite_reason`."""
    def finite(x: float) -> float | None:
        return x if math.isfinite(x) else None
    record: dict[str, Any] = {
        "format": FORMAT, "shader": name, "device": result.device,
        "resolution": result.resolution, "gt_spp": result.gt_spp,
        "noise_floor": result.noise_floor, "views": result.views, "clock": result.clock,
        "harness_ms": result.harness_ms,
        "methods": {k: {"l2": m.l2, "psnr": finite(m.psnr), "ms": m.ms}
                    for k, m in result.methods.items()},
        "per_view_l2": {k: list(m.per_view_l2) for k, m in result.methods.items()},
        "timing_resolution": result.timing_resolution,
    }
    if result.geometry != "plane":  # plane records stay as they were
        record["geometry"] = result.geometry
    if result.shutter:  # a motion-blurred truth (records without one stay as they were)
        record["shutter"] = result.shutter
    nulled: list[str] = []
    record = _null_nonfinite(record, "", nulled)
    if nulled:
        record["nonfinite"] = nulled
        record["nonfinite_reason"] = NONFINITE_REASON
    return record


def _null_nonfinite(value: Any, where: str, nulled: list[str]) -> Any:
    """`value` with every non-finite float replaced by None; the JSON paths of those replaced
    (`methods/1spp/l2`) appended to `nulled`."""
    if isinstance(value, float) and not math.isfinite(value):
        nulled.append(where)
        return None
    if isinstance(value, dict):
        return {k: _null_nonfinite(v, f"{where}/{k}".lstrip("/"), nulled)
                for k, v in value.items()}
    if isinstance(value, list):
        return [_null_nonfinite(v, f"{where}/{i}", nulled) for i, v in enumerate(value)]
    return value


def result_directories(path: str | os.PathLike[str]) -> list[Path]:
    """`path` itself when it holds results.json, else its subdirectories that do (sorted)."""
    root = Path(path)
    if (root / RESULTS_FILE).is_file():
        return [root]
    found = sorted(p.parent for p in root.glob(f"*/{RESULTS_FILE}")) if root.is_dir() else []
    if not found:
        raise BandlimitError([Diagnostic(
            f"no {RESULTS_FILE} here or in a subdirectory" if root.is_dir()
            else "no such directory",
            path=str(root),
            hint="write a result directory with `bandlimit eval ORIGINAL "
                 "CANDIDATE --results DIR`")])
    return found


def load_results(path: str | os.PathLike[str]) -> list[ShaderResults]:
    """Every shader's results under `path` (one result directory, or a directory of them)."""
    return [_load_one(d) for d in result_directories(path)]


MAX_RESULT_TEXT_BYTES = 16 << 20  # results.json and the two shader sources


def _number(x: Any) -> float:
    """A measurement read back: null (non-finite when written) is NaN."""
    return math.nan if x is None else float(x)


def _load_one(directory: Path) -> ShaderResults:
    file = directory / RESULTS_FILE
    try:
        data = json.loads(read_inside(directory, RESULTS_FILE))
        if data.get("format") != FORMAT:
            raise ValueError(f"format {data.get('format')!r}, expected {FORMAT}")
        per_view = data["per_view_l2"]
        methods = {
            name: MethodRecord(
                name, _number(m["l2"]), None if m["psnr"] is None else float(m["psnr"]),
                _number(m["ms"]), tuple(_number(x) for x in per_view.get(name, ())),
                _paths(directory, data["images"].get(name, ())),
                _paths(directory, data["error_images"].get(name, ())))
            for name, m in data["methods"].items()}
        candidate = directory / "bandlimited.glsl"
        return ShaderResults(
            str(data["shader"]), directory, str(data["device"]), int(data["resolution"]),
            int(data["gt_spp"]), _number(data["noise_floor"]), str(data["views"]),
            str(data["clock"]), _number(data.get("harness_ms", 0.0)), methods,
            tuple(int(k) for k in data["curve"]),
            _paths(directory, data["images"].get(GROUND_TRUTH, ())),
            read_inside(directory, "original.glsl"),
            read_inside(directory, candidate.name)
            if candidate.exists() or candidate.is_symlink() else None,
            int(data["timing_resolution"]), dict(data.get("meta", {})))
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise BandlimitError([Diagnostic(
            f"not a readable result directory: {type(exc).__name__}: {exc}", path=str(file),
            hint="write it again with `bandlimit eval ORIGINAL CANDIDATE --results DIR`")]) from exc


def inside(directory: Path, name: str | os.PathLike[str], what: str = "file") -> Path:
    """`directory / name` if it resolves (symbolic links followed) to a regular file inside
    `directory`; else ValueError. A result directory's files never point outside it."""
    root = directory.resolve()
    path = (directory / name).resolve()
    if root not in path.parents:
        raise ValueError(f"{what} {directory / name} points outside the result directory")
    if not path.exists():
        raise ValueError(f"missing {what} {directory / name}")
    if not path.is_file():
        raise ValueError(f"{what} {directory / name} is not a regular file")
    return path


def read_inside(directory: Path, name: str) -> str:
    """The UTF-8 text of a file inside `directory` (see `inside`), size-capped."""
    raw = read_bounded(inside(directory, name), MAX_RESULT_TEXT_BYTES)
    if len(raw) > MAX_RESULT_TEXT_BYTES:
        raise ValueError(f"{name} is larger than {MAX_RESULT_TEXT_BYTES >> 20} MiB")
    return raw.decode("utf-8")


def read_png(path: Path) -> bytes:
    """The bytes of a result image, checked to be a regular file that decodes as a PNG (the
    report embeds them as they are)."""
    if not path.is_file():
        raise BandlimitError([Diagnostic("not a regular file", path=str(path))])
    data = read_image_bytes(path)
    try:
        with Image.open(io.BytesIO(data)) as image:
            if image.format != "PNG":
                raise ValueError(f"a {image.format} image, not a PNG")
            image.verify()
    except (OSError, ValueError, SyntaxError, Image.DecompressionBombError) as exc:
        why = "not an image" if isinstance(exc, UnidentifiedImageError) else str(exc)
        raise BandlimitError([Diagnostic(f"not a PNG image ({why})", path=str(path),
                                         hint="write the result directory again")]) from exc
    return data


def _paths(directory: Path, names: Sequence[str]) -> tuple[Path, ...]:
    return tuple(inside(directory, n, "image") for n in names)
