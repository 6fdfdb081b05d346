"""The one OpenGL context: moderngl on EGL (Mesa llvmpipe on the CPU, or the hardware GPU)."""

from __future__ import annotations

import functools
from typing import Any

import moderngl

from bandlimit.diagnostics import BandlimitError, Diagnostic

_INSTALL_HINT = (
    "bandlimit renders with OpenGL 3.3 through EGL; on Debian install "
    "`libegl1 libegl-mesa0 libgl1-mesa-dri` (Mesa's llvmpipe runs on the CPU)"
)


@functools.cache
def gl_context() -> moderngl.Context:
    """A standalone EGL context with at least OpenGL 3.3, made once per process."""
    try:
        # the stubs type **settings as dict values (they are keyword strings), hence the dict
        settings: dict[str, Any] = {"backend": "egl"}
        return moderngl.create_standalone_context(require=330, **settings)
    except Exception as exc:  # moderngl raises bare Exceptions for every EGL failure
        raise BandlimitError(
            [Diagnostic(f"cannot create an OpenGL 3.3 context: {exc}", path="<render>",
                        hint=_INSTALL_HINT)]
        ) from exc


def device_name(ctx: moderngl.Context | None = None) -> str:
    """The renderer string, e.g. `llvmpipe (LLVM 15.0.6, 256 bits)`."""
    info = (ctx or gl_context()).info
    return str(info.get("GL_RENDERER", "unknown"))


def is_software(ctx: moderngl.Context | None = None) -> bool:
    """True on a CPU rasterizer (llvmpipe, softpipe, swrast), whose timer queries are unreliable."""
    name = device_name(ctx).lower()
    return any(s in name for s in ("llvmpipe", "softpipe", "swrast", "swiftshader"))
