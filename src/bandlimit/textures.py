"""Textures the built-in shaders sample, generated deterministically (nothing is downloaded).

`generated_texture(name)` returns an RGBA uint8 array (row 0 at the top, the renderer's
convention): `random64` is 64×64 texels of independent uniform random bytes from a fixed seed
— the "random texture" of the paper's brick shader, one texel per brick. `SHADER_TEXTURES`
says which sampler of which built-in shader gets which texture; `textures_for(name)` is what
`bandlimit bench` (and tests) pass to the renderer.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType

import numpy as np


def random_texture(size: int, seed: int) -> np.ndarray:
    """size×size RGBA texels, each byte uniform in [0, 255], alpha opaque."""
    rng = np.random.default_rng(np.random.SeedSequence([size, seed]))
    texels = rng.integers(0, 256, size=(size, size, 4), dtype=np.uint8)
    texels[..., 3] = 255
    return texels


GENERATORS: Mapping[str, Callable[[], np.ndarray]] = MappingProxyType({
    "random64": lambda: random_texture(64, 2015),
})

# built-in shader -> {sampler uniform: generated texture}
SHADER_TEXTURES: Mapping[str, Mapping[str, str]] = MappingProxyType({
    "brick": {"bricks_random": "random64"},
})


def generated_texture(name: str) -> np.ndarray:
    try:
        return GENERATORS[name]()
    except KeyError:
        raise KeyError(f"no generated texture {name!r}; known: {', '.join(GENERATORS)}") from None


def textures_for(shader: str) -> dict[str, np.ndarray]:
    """The sampler images a built-in shader needs (empty for most)."""
    return {sampler: generated_texture(tex)
            for sampler, tex in SHADER_TEXTURES.get(shader, {}).items()}
