"""Reading a shader file safely: every way a file can be unusable is a diagnostic.

The size is checked with `stat` before reading, so a huge file is refused without loading it.
Text checks (empty, NUL bytes, non-UTF-8) also apply to strings handed to `parse_shader`.
"""

from __future__ import annotations

import os
from pathlib import Path

from bandlimit.diagnostics import BandlimitError, Diagnostic, SourceFile, Span

MAX_SOURCE_BYTES = 1 << 20  # 1 MiB: far above any real procedural shader (they are < 100 KiB)

_SUPPORTED = ("a GLSL fragment shader as UTF-8 text defining `vec3 shade(vec2 p)`, "
              "Shadertoy's `mainImage`, or `void main()`")


def _fail(message: str, path: str, hint: str) -> BandlimitError:
    return BandlimitError([Diagnostic(message, path=path, hint=hint)])


def check_text(text: str, path: str) -> SourceFile:
    """The `SourceFile` of `text`, or a diagnostic when it holds no shader text."""
    if not text.strip():
        raise _fail("the shader file is empty", path, f"expected {_SUPPORTED}")
    if len(text) > MAX_SOURCE_BYTES:
        raise _fail(f"the shader text is too large ({len(text) / 2**20:.1f} MiB)", path,
                    f"shader sources up to {MAX_SOURCE_BYTES // 2**20} MiB are supported")
    nul = text.find("\0")
    if nul >= 0:
        src = SourceFile(path, text)
        line = text.count("\n", 0, nul) + 1
        col = nul - (text.rfind("\n", 0, nul) + 1) + 1
        raise BandlimitError([Diagnostic(
            "the file contains NUL bytes; it looks binary, not GLSL source",
            Span(src, line, col, line, col + 1), hint=f"expected {_SUPPORTED}")])
    return SourceFile(path, text)


def _decode(raw: bytes, path: str) -> str:
    if b"\0" in raw:
        raise _fail("the file contains NUL bytes; it looks binary, not GLSL source", path,
                    f"expected {_SUPPORTED}")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        raise _fail(f"the file is not valid UTF-8 (bad byte 0x{raw[exc.start]:02x} on line {line})",
                    path, "save the shader as UTF-8 text") from None
    return text[1:] if text.startswith("\ufeff") else text  # drop a byte-order mark


def read_source(path: str | os.PathLike[str]) -> SourceFile:
    """Read and check one shader file."""
    p = Path(path)
    name = str(path)
    try:
        st = p.stat()
    except FileNotFoundError:
        raise _fail("no such file", name, "pass the path of a .glsl file, or a built-in "
                    "shader name such as checker2") from None
    except OSError as exc:
        raise _fail(f"cannot read the file: {exc.strerror}", name, "check the path and its "
                    "permissions") from None
    if p.is_dir():
        raise _fail("this is a directory, not a shader file", name, "pass the path of a .glsl file")
    if st.st_size > MAX_SOURCE_BYTES:
        raise _fail(f"the file is too large ({st.st_size / 2**20:.1f} MiB)", name,
                    f"shader sources up to {MAX_SOURCE_BYTES // 2**20} MiB are supported")
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise _fail(f"cannot read the file: {exc.strerror}", name, "check the path and its "
                    "permissions") from None
    return check_text(_decode(raw, name), name)
