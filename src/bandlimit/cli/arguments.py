"""The arguments several commands share, each defined once, and their value parsers.

A default shown in a help string is read from `bandlimit.defaults`, the value the library
uses, so the help cannot drift from the behaviour.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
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

def print_warnings(warnings: Sequence[str]) -> None:
    """Each warning on stderr, as plain text (user paths may hold rich markup)."""
    err = Console(stderr=True, highlight=False)
    for warning in warnings:
        err.print(f"warning: {warning}", markup=False, soft_wrap=True)


def _integer_at_least(text: str, minimum: int, what: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = minimum - 1
    if value < minimum:
        raise argparse.ArgumentTypeError(f"expected a {what} integer, got {text!r}")
    return value


def positive(text: str) -> int:
    return _integer_at_least(text, 1, "positive")


def nonnegative(text: str) -> int:
    return _integer_at_least(text, 0, "non-negative")


def seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return value


def assignment(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name.isidentifier() or not value:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name, value


def uniform_value(text: str) -> int | float | tuple[float, ...]:
    """`3` an int, `0.5` a float, `1,0.5,0` a vector (GLSL int uniforms need int values)."""
    try:
        parts = [float(x) for x in text.split(",")]
    except ValueError:
        raise BandlimitError([Diagnostic(f"a --uniform value is numbers separated by commas, not "
                                         f"{text!r}", path="<arguments>")]) from None
    if len(parts) > 1:
        return tuple(parts)
    return int(text) if text.strip().lstrip("+-").isdigit() else parts[0]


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
    p.add_argument("--res", type=positive, default=defaults.RESOLUTION,
                   help=f"{what} (default {defaults.RESOLUTION})")


def add_ground_truth_spp(p: argparse.ArgumentParser) -> None:
    p.add_argument("--gt-spp", type=positive, default=defaults.GROUND_TRUTH_SPP,
                   help=f"ground-truth samples per pixel (default {defaults.GROUND_TRUTH_SPP})")


def add_sigma(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sigma", type=float, default=defaults.SIGMA,
                   help=f"pixel filter std. dev. in pixels (default {defaults.SIGMA:g})")


def add_view(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--view", type=int, default=0,
                   help=f"{what}: 0-4 training or 5-9 validation (default 0)")


def add_render_inputs(p: argparse.ArgumentParser) -> None:
    p.add_argument("--uniform", type=assignment, action="append", default=[],
                   metavar="NAME=V[,V..]",
                   help="a uniform's value (repeatable; Shadertoy inputs default to a still frame)")
    p.add_argument("--texture", type=assignment, action="append", default=[], metavar="NAME=IMAGE",
                   help="an image file for a sampler2D (repeatable; mipmapped, trilinear, "
                        "repeating)")


def render_inputs(args: argparse.Namespace) -> dict[str, object]:
    """--uniform and --texture as the renderer's `uniforms` and `textures` arguments."""
    from bandlimit.render.images import read_image

    uniforms = {name: uniform_value(value) for name, value in args.uniform}
    textures = {name: read_image(value) for name, value in args.texture}
    return {"uniforms": uniforms, "textures": textures}
