"""A real client: built-in materials as three.js `ShaderMaterial`s on a mesh, in headless Chromium.

One page (`threejs.html` + `threejs.js`, three.js from `clients/threejs/node_modules`, pinned
by its package-lock.json and inlined: no network when it runs) draws a UV sphere and a torus
knot with each material twice: the original, a `ShaderMaterial` whose `main()` reads
`p = vUv * bl_scale` and calls the built-in's `shade(p)`, and the compiler's drop-in for it
(`bandlimit compile --entry main`: `shade_bl(vUv, dFdx(vUv), dFdy(vUv))`), used as it is. Every
image is a mean of frames rendered with sub-pixel offsets of the projection into a float32
target, read back as float32: the ground truth with `gt_frames` Gaussian offsets of the
renderer's σ, the baseline with 16 of them (`render.sampling.sample_table`, the renderer's own
Gaussian table), 1 spp and ours at the pixel centre. L2 is `render.metrics.l2_error` over the
pixels the surface covers in every ground-truth sample and whose footprint holds no jump of
the UV parametrisation (silhouettes, self-occlusion, the poles: coverage, not shading).
"""

from __future__ import annotations

import base64
import json
import math
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from importlib import resources
from pathlib import Path
from string import Template
from typing import Any, Literal

import numpy as np
from scipy.ndimage import binary_dilation

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, Result, compile_program
from bandlimit.defaults import BASELINE_SPP, GROUND_TRUTH_SEED, SIGMA
from bandlimit.files import write_atomic
from bandlimit.front.glsl import load_shader, parse_shader
from bandlimit.render.images import write_png
from bandlimit.render.metrics import l2_error
from bandlimit.render.sampling import Sampling, sample_table
from bandlimit.render.scene import Camera
from bandlimit.report.browser import OpenPage, chromium, open_page
from bandlimit.shaders import builtin_path
from bandlimit.textures import SHADER_TEXTURES, generated_texture

THREE_DIR = Path(__file__).resolve().parents[3] / "clients" / "threejs"
MATERIALS = ("checker2", "circles1", "brick")
# p-units per period of each material's pattern: bl_scale = the geometry's periods × this
MATERIAL_PERIOD: Mapping[str, float] = {"checker2": 1.0, "circles1": 0.1, "brick": 1.0}
METHODS = ("1spp", f"{BASELINE_SPP}spp", "bandlimited")
# three.js `ShaderMaterial` form (no `glslVersion`): three.js prepends `#version 300 es` and
# maps `varying`/`gl_FragColor` (`bandlimit.inputs.THREE_FRAGMENT_PRELUDE`), the form the
# compiler reads and writes back as a drop-in.
VERTEX_SHADER = """varying vec2 vUv;
void main() {
    vUv = uv;
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
"""
# the UV parametrisation itself, for the mask of its jumps
UV_FRAGMENT = """varying vec2 vUv;
void main() { gl_FragColor = vec4(vUv, 0.0, 1.0); }
"""
UV_JUMP = 0.05  # a neighbour this far in u or v (periodically) is another part of the surface
# The original material: a built-in's `shade(p)` read at `p = vUv * bl_scale`.
MATERIAL_MAIN = """
uniform vec2 bl_scale;
varying vec2 vUv;
vec4 bl_rgba(float c) { return vec4(vec3(c), 1.0); }
vec4 bl_rgba(vec3 c) { return vec4(c, 1.0); }
vec4 bl_rgba(vec4 c) { return vec4(c.rgb, 1.0); }
void main() {
    vec2 p = vUv * bl_scale;
    gl_FragColor = bl_rgba(shade(p));
}
"""


@dataclass(frozen=True)
class Pinhole:
    """A three.js PerspectiveCamera: position, lookAt target, up, vertical fov in degrees."""

    position: tuple[float, float, float]
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov: float = 45.0
    near: float = 0.1
    far: float = 100.0

    def camera(self, width: int, height: int) -> Camera:
        """The same camera as our renderer's ray generator (`render.scene.Camera`): window
        position (0, 0) is the bottom-left corner, as in gl_FragCoord."""
        eye, target = np.array(self.position), np.array(self.target)
        forward = (target - eye) / np.linalg.norm(target - eye)
        right = np.cross(forward, np.array(self.up))
        right /= np.linalg.norm(right)
        up = np.cross(right, forward)
        tan_half, aspect = math.tan(math.radians(self.fov) / 2), width / height
        dir0 = forward - tan_half * aspect * right - tan_half * up
        return Camera(tuple(eye), tuple(dir0), tuple(right * (2 * tan_half * aspect / width)),
                      tuple(up * (2 * tan_half / height)))


@dataclass(frozen=True)
class Geometry:
    kind: str  # a three.js geometry the page builds: "sphere" or "torusknot"
    args: tuple[float, ...]  # its constructor's arguments
    camera: Pinhole
    periods: tuple[float, float]  # pattern periods over u and v in [0, 1]: about square cells


GEOMETRIES: Mapping[str, Geometry] = {
    # circumference 2π against the meridian's π
    "sphere": Geometry("sphere", (1.0, 256, 128), Pinhole((0.0, 1.2, 3.0)), (64.0, 32.0)),
    # the (2, 3) knot's centre line is 15.9 long, its tube 2π·0.3 = 1.88 round
    "torusknot": Geometry("torusknot", (1.0, 0.3, 512, 48, 2, 3),
                          Pinhole((0.4, 1.6, 4.6)), (128.0, 16.0)),
}


@dataclass(frozen=True)
class ThreeOptions:
    resolution: int = 256
    gt_frames: int = 512  # Gaussian offsets of the ground truth
    spp: int = BASELINE_SPP
    sigma: float = SIGMA
    materials: tuple[str, ...] = MATERIALS
    geometries: tuple[str, ...] = tuple(GEOMETRIES)
    three_dir: Path = THREE_DIR
    mask_radius: int = 4  # pixels: a σ = 1 kernel's footprint, 4σ


@dataclass(frozen=True)
class CaseResult:
    geometry: str
    material: str
    scale: tuple[float, float]
    pixels: int  # the pixels measured (the mask)
    l2: Mapping[str, float]  # METHODS → L2 against the ground truth
    noise_floor: float  # the ground truth's own noise: half its even and odd frames' L2


@dataclass(frozen=True)
class CheckResult:
    cases: tuple[CaseResult, ...]
    problems: tuple[str, ...]  # console errors, page errors, requests that left the page
    revision: str  # three.js's REVISION
    renderer: str  # the WebGL renderer string
    options: ThreeOptions = field(default_factory=ThreeOptions)

    @property
    def passed(self) -> bool:
        """No console error, and ours below the baseline on every case."""
        base = f"{self.options.spp}spp"
        return not self.problems and all(c.l2["bandlimited"] < c.l2[base] for c in self.cases)


class MissingThreeJs(RuntimeError):
    """clients/threejs/node_modules is not installed (scripts/setup.sh runs npm ci)."""


def three_import_map(three_dir: Path) -> str:
    """An import map resolving "three" to the installed build, inlined as data: URLs (a
    file:// page cannot import a module file). three.module.js imports './three.core.js'
    relatively, which no data: URL can resolve: it is pointed at a bare name instead."""
    build = three_dir / "node_modules" / "three" / "build"
    if not (build / "three.module.js").is_file():
        raise MissingThreeJs(f"{build / 'three.module.js'} is missing: run scripts/setup.sh "
                             f"(npm ci in {three_dir})")
    core = (build / "three.core.js").read_text("utf-8")
    module = (build / "three.module.js").read_text("utf-8")
    relative = "from './three.core.js'"
    if relative not in module:
        raise MissingThreeJs(f"{build / 'three.module.js'} does not import {relative}: "
                             "not the pinned three.js build")
    module = module.replace(relative, "from 'three/core'")

    def url(text: str) -> str:
        return "data:text/javascript;base64," + base64.b64encode(text.encode()).decode()
    return json.dumps({"imports": {"three": url(module), "three/core": url(core)}})


def material_shader(name: str) -> str:
    """Built-in `name` as a three.js `ShaderMaterial` fragment shader: what a user hands the
    compiler (its ES 3.00 `shade` form, then a `main()` reading the mesh's `vUv`)."""
    path = builtin_path(name)
    if path is None:
        raise ValueError(f"no built-in shader {name!r}")
    return emit_program(load_shader(path), EmitOptions(target="es300", as_kind="shade")) \
        + MATERIAL_MAIN


def scale_of(geometry: Geometry, material: str) -> tuple[float, float]:
    """`bl_scale` of `material` on `geometry`: whole periods around u and v."""
    return (geometry.periods[0] * MATERIAL_PERIOD[material],
            geometry.periods[1] * MATERIAL_PERIOD[material])


def bandlimited_material(material: str, name: str) -> Result:
    """The compiler's drop-in for `material` with every site replaced, as `bandlimit compile
    material.frag --entry main --no-verify` writes it: the output reads `vUv` and takes its
    footprint from `dFdx`/`dFdy` of it. (Unverified, as before: the page measures the rules,
    not verification's choice of sites, and the report layer does not render through search.)"""
    return compile_program(parse_shader(material, f"{name}.frag", "main"), CompileOptions())


def page_config(options: ThreeOptions) -> dict[str, Any]:
    """Everything the page draws, from Python: shader strings, geometries, cameras, textures."""
    materials: dict[str, Any] = {"uv": {"fragment": UV_FRAGMENT, "textures": []}}
    texture_names: set[str] = set()
    for name in options.materials:
        original = material_shader(name)
        ours = bandlimited_material(original, name)
        bound = [{"uniform": u, "texture": t} for u, t in SHADER_TEXTURES.get(name, {}).items()]
        texture_names.update(b["texture"] for b in bound)
        materials[f"{name}/original"] = {"fragment": original, "textures": bound}
        materials[f"{name}/bandlimited"] = {"fragment": ours.glsl, "textures": bound}
    textures = {}
    for name in sorted(texture_names):
        image = generated_texture(name)[::-1]  # row 0 at the bottom, as upload_texture sends it
        textures[name] = {"width": image.shape[1], "height": image.shape[0],
                          "rgba": base64.b64encode(np.ascontiguousarray(image).tobytes()).decode()}
    geometries = {n: {"kind": g.kind, "args": list(g.args), "camera": asdict(g.camera)}
                  for n, g in GEOMETRIES.items() if n in options.geometries}
    return {"resolution": options.resolution, "vertexShader": VERTEX_SHADER,
            "materials": materials, "textures": textures, "geometries": geometries}


def write_page(path: Path, options: ThreeOptions = ThreeOptions()) -> Path:
    """The self-contained check page (three.js inline, no external request)."""
    files = resources.files("bandlimit.report")
    template = Template(files.joinpath("threejs.html").read_text("utf-8"))
    config = json.dumps(page_config(options)).replace("</", "<\\/")
    text = template.substitute(importmap=three_import_map(options.three_dir), config=config,
                               script=files.joinpath("threejs.js").read_text("utf-8"),
                               resolution=options.resolution)
    write_atomic(path, text)
    return path


def _floats(b64: str, resolution: int) -> np.ndarray:
    """A page image: (resolution, resolution, 4) float32, row 0 at the bottom."""
    return np.frombuffer(base64.b64decode(b64), dtype=np.float32).reshape(resolution, resolution, 4)


def offsets(kind: Literal["center", "gaussian"], count: int, seed: int,
            sigma: float) -> list[list[float]]:
    """Projection offsets in pixels: the renderer's own sample table (its first set)."""
    if kind == "center":
        return [[0.0, 0.0]]
    table = sample_table(Sampling(kind="gaussian", count=count, seed=seed, sigma=sigma))
    return table[0, :, :2].astype(float).tolist()


def measured_pixels(coverage: np.ndarray, uv: np.ndarray, radius: int) -> np.ndarray:
    """Pixels covered by every ground-truth sample and farther than `radius` from a jump of
    the UV parametrisation (u and v compared periodically: a seam of [0, 1) is no jump)."""
    jump = np.zeros(coverage.shape, dtype=bool)
    for axis in (0, 1):
        d = np.abs(np.diff(uv[..., :2], axis=axis))
        d = np.minimum(d, 1.0 - d).max(axis=-1) > UV_JUMP
        lo = [slice(None)] * 2
        hi = [slice(None)] * 2
        lo[axis], hi[axis] = slice(0, -1), slice(1, None)
        jump[tuple(lo)] |= d
        jump[tuple(hi)] |= d
    yy, xx = np.mgrid[-radius:radius + 1, -radius:radius + 1]
    near_jump = binary_dilation(jump, structure=xx**2 + yy**2 <= radius**2)
    return (coverage >= 1.0 - 1e-6) & ~near_jump


class _Page:
    """The open check page: one accumulate() call per image."""

    def __init__(self, opened: OpenPage, options: ThreeOptions) -> None:
        self.opened, self.options = opened, options

    def images(self, geometry: str, material: str, scale: tuple[float, float],
               frames: list[list[float]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The mean of the frames and the means of its even and odd frames."""
        job = {"geometry": geometry, "material": material, "scale": list(scale),
               "offsets": frames}
        out = self.opened.page.evaluate("job => window.blThree.accumulate(job)", job)
        res = self.options.resolution
        return _floats(out["mean"], res), _floats(out["even"], res), _floats(out["odd"], res)


def _case(page: _Page, geometry: str, material: str, mask_uv: np.ndarray,
          images_dir: Path | None) -> CaseResult:
    opts = page.options
    scale = scale_of(GEOMETRIES[geometry], material)
    truth_offsets = offsets("gaussian", opts.gt_frames, GROUND_TRUTH_SEED, opts.sigma)
    truth, even, odd = page.images(geometry, f"{material}/original", scale, truth_offsets)
    mask = measured_pixels(truth[..., 3], mask_uv, opts.mask_radius)
    centre = offsets("center", 1, 0, opts.sigma)
    baseline = offsets("gaussian", opts.spp, 0, opts.sigma)
    images = {"1spp": page.images(geometry, f"{material}/original", scale, centre)[0],
              f"{opts.spp}spp": page.images(geometry, f"{material}/original", scale, baseline)[0],
              "bandlimited": page.images(geometry, f"{material}/bandlimited", scale, centre)[0]}
    if images_dir is not None:
        shown = {"truth": truth, **images, "mask": np.repeat(mask[..., None], 3, axis=-1)}
        for method, image in shown.items():
            write_png(images_dir / f"{geometry}_{material}_{method}.png", image.astype(float))

    def l2(image: np.ndarray, reference: np.ndarray) -> float:
        return l2_error(image[mask][None], reference[mask][None])
    return CaseResult(geometry, material, scale, int(mask.sum()),
                      {k: l2(v, truth) for k, v in images.items()}, l2(even, odd) / 2.0)


@contextmanager
def check_page(options: ThreeOptions, directory: Path) -> Iterator[OpenPage]:
    """The written page, open in headless Chromium and ready."""
    path = write_page(directory / "threejs_check.html", options)
    with chromium() as context:
        opened = open_page(context, path)
        opened.page.wait_for_function("window.blThree && window.blThree.ready",
                                      timeout=60_000)
        yield opened


def measure(opened: OpenPage, options: ThreeOptions, images_dir: Path | None = None
            ) -> CheckResult:
    """Every geometry × material on the open page: L2 of 1 spp, the baseline and ours against
    the ground truth (with `images_dir`, each case's PNGs: the ground truth, every method and
    the measured pixels in white)."""
    page, cases = _Page(opened, options), []
    for geometry in options.geometries:
        uv = page.images(geometry, "uv", (1.0, 1.0), offsets("center", 1, 0, options.sigma))[0]
        cases += [_case(page, geometry, m, uv, images_dir) for m in options.materials]
    info = opened.page.evaluate("[window.blThree.revision, window.blThree.renderer]")
    return CheckResult(tuple(cases), tuple(opened.problems()), str(info[0]), str(info[1]), options)


def run_check(options: ThreeOptions, directory: Path, images: bool = False) -> CheckResult:
    """Write the page into `directory`, open it and `measure` (the images there too)."""
    with check_page(options, directory) as opened:
        return measure(opened, options, directory if images else None)


def format_table(result: CheckResult) -> str:
    """A Markdown table: one row per geometry and material."""
    base = f"{result.options.spp}spp"
    lines = [f"three.js r{result.revision}, {result.renderer}; {result.options.resolution}², "
             f"ground truth {result.options.gt_frames} jittered frames, σ = {result.options.sigma}",
             "", f"| geometry | material | pixels | L2 1spp | L2 {base} | L2 ours | ours / {base} "
             "| noise floor |", "|---|---|---|---|---|---|---|---|"]
    for c in result.cases:
        lines.append(f"| {c.geometry} | {c.material} | {c.pixels} | {c.l2['1spp']:.4f} | "
                     f"{c.l2[base]:.4f} | {c.l2['bandlimited']:.4f} | "
                     f"{c.l2['bandlimited'] / c.l2[base]:.2f} | {c.noise_floor:.4f} |")
    lines.append("")
    lines.append("console errors: " + ("; ".join(result.problems) if result.problems else "none"))
    return "\n".join(lines)
