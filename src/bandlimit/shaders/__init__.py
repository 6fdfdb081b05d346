"""The built-in shaders (the paper's Table 2 suite, its listings, and Yang & Barnes 2018's
suite), shipped as GLSL files in `vec3 shade(vec2 p)` form.

- Suite A (`SUITE_A`): the eleven shaders of the paper's Table 2, in its order. `checker` is
  the paper's Listing 2 (`step` of `fract`; 3 lines, 4 exprs, as Table 2's checker), so it is an
  alias of `checker2.glsl` rather than a copy; `checker1` (Listing 1) and `circles1`
  (Listing 3) are the other listings.
- Suite B (`SUITE_B`, files in `suite_b/`): GLSL versions of the seven shaders of Yang &
  Barnes 2018 (`reference/yang2018.md` §4), on the plane with their constant lighting.

A shader that samples a texture gets it from `bandlimit.textures.textures_for(name)`.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

SUITE_A: tuple[str, ...] = ("step", "ridges", "pulse", "noise1", "checker", "circles1", "wood",
                            "brick", "noise2", "circles2", "perlin")
SUITE_B: tuple[str, ...] = ("checkerboard", "circles", "color_circles", "zigzag", "sin_quadratic",
                            "fire", "bricks")
SUITES: dict[str, tuple[str, ...]] = {"a": SUITE_A, "b": SUITE_B, "all": SUITE_A + SUITE_B}
ALIASES: dict[str, str] = {"checker": "checker2"}
SUITE_B_DIR = "suite_b"


def _glsl_names(folder: str | None = None) -> list[str]:
    root = resources.files(__name__)
    base = root.joinpath(folder) if folder else root
    if not base.is_dir():
        return []
    return sorted(p.name[:-5] for p in base.iterdir() if p.name.endswith(".glsl"))


def builtin_names() -> list[str]:
    """Every built-in shader name: top-level files, Suite B and the aliases."""
    return sorted(set(_glsl_names()) | set(_glsl_names(SUITE_B_DIR)) | set(ALIASES))


def builtin_path(name: str) -> Path | None:
    """The file of built-in shader `name` (`checker2`, `checker`, `zigzag`), or None."""
    name = ALIASES.get(name, name)
    root = resources.files(__name__)
    for candidate in (root.joinpath(f"{name}.glsl"), root.joinpath(SUITE_B_DIR, f"{name}.glsl")):
        path = Path(str(candidate))
        if path.is_file():
            return path
    return None


def suite(name: str) -> tuple[str, ...]:
    """The shader names of suite `a`, `b` or `all`."""
    try:
        return SUITES[name]
    except KeyError:
        raise KeyError(f"no suite {name!r}; known: {', '.join(SUITES)}") from None
