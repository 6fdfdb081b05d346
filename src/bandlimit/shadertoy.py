"""Shadertoy's inputs: the one table of the uniforms a Shadertoy shader reads undeclared.

Two layers need it and neither may import the other: the front end declares these names
implicitly when a `mainImage` shader reads them (and for glslang), and the renderer and the
viewer declare the ones a text uses and set them to a still frame. So the table lives at the
bottom, beside `defaults`, and imports nothing from the package: any layer may read it. The
front end turns the GLSL type names into IR types; the renderer writes them into its wrapper.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

Still = float | int | tuple[float, ...]


@dataclass(frozen=True)
class ShadertoyInput:
    glsl_type: str  # the GLSL type name of the uniform (of each element for an array)
    still: Still | None  # its value in a still frame; None: set per render (textures, sizes)
    array: int = 0  # > 0: a uniform array of this many elements

    def declaration(self, name: str) -> str:
        return f"uniform {self.glsl_type} {name}" + (f"[{self.array}]" if self.array else "") + ";"


CHANNELS = tuple(f"iChannel{i}" for i in range(4))

# In declaration order: the scalars and vectors, the four channels, the channels' sizes.
# iResolution's still value is a placeholder: the renderer sets (width, height, 1) per render.
INPUTS: Mapping[str, ShadertoyInput] = MappingProxyType({
    "iResolution": ShadertoyInput("vec3", (0.0, 0.0, 1.0)),
    "iTime": ShadertoyInput("float", 0.0),
    "iTimeDelta": ShadertoyInput("float", 0.0),
    "iFrameRate": ShadertoyInput("float", 60.0),
    "iFrame": ShadertoyInput("int", 0),
    "iMouse": ShadertoyInput("vec4", (0.0, 0.0, 0.0, 0.0)),
    "iDate": ShadertoyInput("vec4", (0.0, 0.0, 0.0, 0.0)),
    "iSampleRate": ShadertoyInput("float", 44100.0),
    **{name: ShadertoyInput("sampler2D", None) for name in CHANNELS},
    "iChannelResolution": ShadertoyInput("vec3", None, array=4),
})


def still_frame(width: int, height: int) -> dict[str, Still]:
    """The value of every input that has one in a still frame of a `width`×`height` image."""
    values = {name: i.still for name, i in INPUTS.items() if i.still is not None}
    values["iResolution"] = (float(width), float(height), 1.0)
    return values
