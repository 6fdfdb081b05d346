"""The arguments several commands share, each defined once, and their value parsers.

A default shown in a help string is read from `bandlimit.defaults`, the value the library
uses, so the help cannot drift from the behaviour.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import get_args

from rich.console import Console

from bandlimit import defaults
from bandlimit.diagnostics import BandlimitError, Diagnostic

Subparsers = argparse._SubParsersAction


def resolve_shader_path(name: str) -> Path:
    """A file path, or the name of a built-in shader (`checker2`)."""
    path = Path(name)
    if path.exists() or "/" in name or name.endswith(".glsl"):
        return path
    from bandlimit.shaders import builtin_path

    return builtin_path(name) or path


def argument_error(message: str, hint: str | None = None) -> BandlimitError:
    return BandlimitError([Diagnostic(message, path="<arguments>", hint=hint)])


# -- value parsers --------------------------------------------------------------------------
# Every numeric option goes through `bounded`: a finite number in a range that means
# something. The upper limits keep a run's memory and time finite (docs/security.md).

MAX_RESOLUTION = 4096  # image width and height: 4096² float RGBA is 256 MiB per image
MAX_SPP = 1 << 16  # samples per pixel of any render or ground truth
MAX_SIGMA = 64.0  # pixel kernel std. dev. in pixels: wider is a blur of the whole image
MIN_SIGMA = 1e-3
MAX_SEED = 2**64 - 1
MAX_FRAMES = 10_000
MAX_COUNT = 1_000_000  # population, generations, restarts
MAX_JOBS = 256  # local worker processes, each with its own GL context
MAX_SECONDS = 7 * 24 * 3600.0
FLOAT32_MAX = 3.4028234663852886e38  # a float uniform is a GLSL float
INT32 = (-(2**31), 2**31 - 1)


def plain_console(stderr: bool = False) -> Console:
    """A console that prints text as it is: user paths and sources may hold rich markup
    (`[/x]`, `[red]`) or emoji codes (`:x:`), none of which may be interpreted."""
    return Console(stderr=stderr, markup=False, emoji=False, highlight=False, soft_wrap=True)


def print_warnings(warnings: Sequence[str]) -> None:
    """Each warning on stderr, as plain text (user paths may hold rich markup)."""
    err = plain_console(stderr=True)
    for warning in warnings:
        err.print(f"warning: {warning}", soft_wrap=True)


def _in_range(value: float, low: float, high: float, low_open: bool) -> bool:
    above = value > low if low_open else value >= low
    return math.isfinite(value) and above and value <= high


def bounded(kind: type[int] | type[float], low: float, high: float, what: str,
            low_open: bool = False) -> Callable[[str], float]:
    """An argparse `type`: `kind` parsed from the text, finite, in [low, high] (or (low, high]
    with `low_open`), else an error that says the range."""
    def show(x: float) -> str:
        return str(int(x)) if kind is int else f"{x:g}"

    left = "(" if low_open else "["
    expected = (f"{what}: a finite {'integer' if kind is int else 'number'} in "
                f"{left}{show(low)}, {show(high)}]")

    def parse(text: str) -> float:
        try:
            value = kind(text.strip())
        except (ValueError, OverflowError):
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}") from None
        if not _in_range(value, low, high, low_open):
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}")
        return value

    parse.__name__ = what  # argparse names the type in some messages
    return parse


positive = bounded(int, 1, MAX_COUNT, "a positive count")
nonnegative = bounded(int, 0, MAX_COUNT, "a non-negative count")
seconds = bounded(float, 0, MAX_SECONDS, "a positive number of seconds", low_open=True)
resolution = bounded(int, 1, MAX_RESOLUTION, "a width and height in pixels")
samples = bounded(int, 1, MAX_SPP, "samples per pixel")
sigma = bounded(float, MIN_SIGMA, MAX_SIGMA, "a kernel std. dev. in pixels")
seed = bounded(int, 0, MAX_SEED, "a non-negative seed")
frames = bounded(int, 1, MAX_FRAMES, "a number of frames")
jobs = bounded(int, 1, MAX_JOBS, "a number of worker processes")
cost_ratio = bounded(float, 0, 1e6, "a cost ratio", low_open=True)
shutter = bounded(float, 0, 1e4, "a shutter interval in the clock's units (0: none)")
shutter_steps = bounded(int, 1, defaults.MAX_SHUTTER_STEPS, "helpers per moving site")


def ray_address(text: str) -> str:
    """`auto`, `local`, `HOST:PORT` or `ray://HOST:PORT`: one word, as `ray.init` takes it."""
    value = text.strip()
    if not value or any(c.isspace() or not c.isprintable() for c in value):
        raise argparse.ArgumentTypeError(f"expected auto, local or a Ray address, got {text!r}")
    return value


def assignment(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name.isidentifier() or not value:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name, value


def _uniform_number(part: str, text: str) -> float:
    try:
        value = float(part)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or abs(value) > FLOAT32_MAX:
        raise argument_error(f"a --uniform value is finite numbers (at most {FLOAT32_MAX:.4g} "
                             f"in size) separated by commas, not {text!r}")
    return value


def uniform_value(text: str) -> int | float | tuple[float, ...]:
    """`3` an int, `0.5` a float, `1,0.5,0` a vector (GLSL int uniforms need int values)."""
    parts = [_uniform_number(x, text) for x in text.split(",")]
    if len(parts) > 1:
        return tuple(parts)
    if text.strip().lstrip("+-").isdigit():
        value = int(text)
        if not INT32[0] <= value <= INT32[1]:
            raise argument_error(f"an integer --uniform value fits in 32 bits, not {text!r}")
        return value
    return parts[0]


# -- argument definitions -------------------------------------------------------------------

def add_shader(p: argparse.ArgumentParser, example: str = "checker2") -> None:
    p.add_argument("shader", help=f"a GLSL file, or the name of a built-in shader (e.g. {example})")


def add_entry(p: argparse.ArgumentParser, whose: str = "the ") -> None:
    p.add_argument("--entry",
                   help=f"{whose}entry-point function (default: shade, mainImage or main)")


def add_target(p: argparse.ArgumentParser, what: str = "GLSL dialect",
               extra: Sequence[str] = ()) -> None:
    from bandlimit.back.glsl import Target

    choices = (*get_args(Target), *extra)  # `extra`: targets beyond GLSL (compile's)
    p.add_argument("--target", choices=choices, default=choices[0],
                   help=f"{what} (default {choices[0]})")


def add_resolution(p: argparse.ArgumentParser, what: str = "image width and height") -> None:
    p.add_argument("--res", type=resolution, default=defaults.RESOLUTION,
                   help=f"{what} (default {defaults.RESOLUTION})")


def add_ground_truth_spp(p: argparse.ArgumentParser) -> None:
    p.add_argument("--gt-spp", type=samples, default=defaults.GROUND_TRUTH_SPP,
                   help=f"ground-truth samples per pixel (default {defaults.GROUND_TRUTH_SPP})")


def add_sigma(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sigma", type=sigma, default=defaults.SIGMA,
                   help=f"pixel filter std. dev. in pixels (default {defaults.SIGMA:g})")


def add_shutter(p: argparse.ArgumentParser, what: str, steps: bool = False) -> None:
    """--shutter T: motion blur over [t0 − T/2, t0 + T/2] of the time uniform (docs/compiler.md,
    "Motion blur"); t0 is the uniform's value (--uniform iTime=…, default 0). `steps` adds
    --shutter-steps K (the compiler's helpers per moving site)."""
    from bandlimit.inputs import TIME_UNIFORMS

    p.add_argument("--shutter", type=shutter, default=0.0, metavar="T",
                   help=f"motion blur: {what} over a shutter of T (in the clock's units) about "
                   f"the time uniform's value ({', '.join(TIME_UNIFORMS)}; default: none)")
    if steps:
        p.add_argument("--shutter-steps", type=shutter_steps,
                       default=defaults.SHUTTER_STEPS, metavar="K",
                       help="with --shutter: helpers per moving site, one per K-th of the "
                       f"shutter (1-{defaults.MAX_SHUTTER_STEPS}; 1: one Gaussian of the "
                       f"shutter's variance; default {defaults.SHUTTER_STEPS})")


def add_view(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--view", type=int, default=0,
                   help=f"{what}: 0-4 training or 5-9 validation (default 0)")


def add_geometry(p: argparse.ArgumentParser, every: bool = False,
                 help_text: str | None = None) -> None:
    """--geometry: the scene's surface (`render.scene.GEOMETRIES`, or a FILE.obj mesh);
    `every` adds `all`; `help_text` replaces the help's first clause."""
    from bandlimit.render.scene import GEOMETRIES

    choices = (*GEOMETRIES, "all") if every else GEOMETRIES

    def geometry(text: str) -> str:
        if text in choices:
            return text
        if text.lower().endswith(".obj"):  # read (and its errors reported) where it is drawn
            from bandlimit.render.mesh import shipped_mesh

            if Path(text).is_file():
                return text
            shipped = shipped_mesh(text)  # a shipped mesh by name: torusknot.obj
            if shipped is None:
                raise argparse.ArgumentTypeError(f"no mesh file {text!r}")
            return shipped
        raise argparse.ArgumentTypeError(
            f"invalid choice: {text!r} (choose from {', '.join(choices)} or a FILE.obj)")

    p.add_argument("--geometry", type=geometry, default="plane",
                   metavar="{" + ",".join(choices) + ",FILE.obj}",
                   help=(help_text or "the surface the shader is drawn on")
                   + ": the plane (p = P.xy), or an "
                   "object whose uv is p, seen from orbit views: an analytic one or a "
                   "triangle mesh with UVs (an OBJ file, or torusknot.obj: the shipped "
                   "one); only the pixels it covers "
                   "fully are scored (default plane" + ("; all: each in turn)" if every else ")"))


def add_batch(p: argparse.ArgumentParser, what: str) -> None:
    """Where a directory's shaders run (docs/scale.md)."""
    group = p.add_mutually_exclusive_group()
    group.add_argument("--jobs", type=jobs, default=1, metavar="N",
                       help=f"{what}: N local worker processes, each with its own GL context "
                       "(default 1: this process)")
    group.add_argument("--ray", type=ray_address, metavar="auto|local|ADDRESS",
                       help=f"{what}: on a Ray cluster (pip install 'bandlimit[cluster]')")


def add_cost_bound(p: argparse.ArgumentParser, pareto: bool = True) -> None:
    """The error–cost search's bound (static SPIR-V ops on the heaviest path; docs/search.md)."""
    p.add_argument("--max-cost", type=cost_ratio, metavar="X",
                   help="error–cost search: the output's static cost at most X times the "
                   "original's")
    p.add_argument("--max-cost-16spp", type=cost_ratio, metavar="X",
                   help="error–cost search: the output's static cost at most X times 16-spp "
                   "supersampling's")
    if pareto:
        p.add_argument("--pareto", action="store_true",
                       help="error–cost search: log every non-dominated genome's error and "
                       "static cost (the Pareto front)")


def add_render_inputs(p: argparse.ArgumentParser) -> None:
    p.add_argument("--uniform", type=assignment, action="append", default=[],
                   metavar="NAME=V[,V..]",
                   help="a uniform's value (repeatable; Shadertoy inputs default to a still frame)")
    p.add_argument("--texture", type=assignment, action="append", default=[], metavar="NAME=IMAGE",
                   help="an image file for a sampler2D (repeatable; mipmapped, trilinear, "
                        "repeating)")


def render_inputs(args: argparse.Namespace, sources: Sequence[str] = (),
                  declared: frozenset[str] | None = None) -> dict[str, object]:
    """--uniform and --texture as the renderer's `uniforms` and `textures` arguments; each
    name must be a uniform that one of `sources` (GLSL texts) or `declared` declares, or one
    of Shadertoy's inputs."""
    from bandlimit.render.images import read_image
    from bandlimit.shadertoy import INPUTS
    from bandlimit.sources import declared_uniforms

    known = set(declared or ()) | set(INPUTS)  # Shadertoy's inputs: declared where they are read
    for text in sources:
        known |= declared_uniforms(text)
    for flag, name in [("--uniform", n) for n, _ in args.uniform] + [
            ("--texture", n) for n, _ in args.texture]:
        if name not in known:
            raise argument_error(f"{flag} {name}=...: the shader has no uniform {name!r}",
                                 f"its uniforms: {', '.join(sorted(known - set(INPUTS))) or 'none'}"
                                 " (and Shadertoy's inputs)")
    uniforms = {name: uniform_value(value) for name, value in args.uniform}
    textures = {name: read_image(value) for name, value in args.texture}
    return {"uniforms": uniforms, "textures": textures}
