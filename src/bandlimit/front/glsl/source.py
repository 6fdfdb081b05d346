"""Reading a shader file safely: every way a file can be unusable is a diagnostic.

The size is checked with `stat` before reading, so a huge file is refused without loading it.
Text checks (empty, NUL bytes, non-UTF-8) also apply to strings handed to `parse_shader`.
"""

from __future__ import annotations

import os
from pathlib import Path

from bandlimit.diagnostics import BandlimitError, Diagnostic, SourceFile, Span
from bandlimit.files import read_bounded

MAX_SOURCE_BYTES = 1 << 20  # 1 MiB: far above any real procedural shader (they are < 100 KiB)

_SUPPORTED = ("a GLSL fragment shader as UTF-8 text defining `vec3 shade(vec2 p)`, "
              "Shadertoy's `mainImage`, or `void main()`")


def _fail(message: str, path: str, hint: str) -> BandlimitError:
    return BandlimitError([Diagnostic(message, path=path, hint=hint)])


def _at(path: str, text: str, offset: int, message: str, hint: str) -> BandlimitError:
    """A diagnostic at character `offset` of `text` (shown with NULs made visible)."""
    src = SourceFile(path, text.replace("\0", "\ufffd"))
    line = text.count("\n", 0, offset) + 1
    col = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return BandlimitError([Diagnostic(message, Span(src, line, col, line, col + 1), hint)])


_BINARY = "the file contains NUL bytes; it looks binary, not GLSL source"


def check_text(text: str, path: str) -> SourceFile:
    """The `SourceFile` of `text`, or a diagnostic when it holds no shader text."""
    if not text.strip():
        src = SourceFile(path, text)
        raise BandlimitError([Diagnostic("the shader file is empty", Span(src, 1, 1, 1, 2),
                                         f"expected {_SUPPORTED}")])
    if len(text) > MAX_SOURCE_BYTES:
        raise _fail(f"the shader text is too large ({len(text) / 2**20:.1f} MiB)", path,
                    f"shader sources up to {MAX_SOURCE_BYTES // 2**20} MiB are supported")
    nul = text.find("\0")
    if nul >= 0:
        raise _at(path, text, nul, _BINARY, f"expected {_SUPPORTED}")
    return SourceFile(path, text)


def _decode(raw: bytes, path: str) -> str:
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        good = raw[:exc.start].decode("utf-8")
        shown = raw.decode("utf-8", "replace")
        if b"\0" in raw:
            nul = raw.index(b"\0")
            raise _at(path, shown, len(raw[:nul].decode("utf-8", "replace")), _BINARY,
                      f"expected {_SUPPORTED}") from None
        raise _at(path, shown, len(good),
                  f"the file is not valid UTF-8 (byte 0x{raw[exc.start]:02x})",
                  "save the shader as UTF-8 text") from None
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
    try:  # a pipe or /dev/stdin has no size to stat: read at most one byte past the limit
        raw = read_bounded(p, MAX_SOURCE_BYTES)
    except OSError as exc:
        raise _fail(f"cannot read the file: {exc.strerror}", name, "check the path and its "
                    "permissions") from None
    if len(raw) > MAX_SOURCE_BYTES:
        raise _fail("the input is too large (more than 1 MiB)", name,
                    f"shader sources up to {MAX_SOURCE_BYTES // 2**20} MiB are supported")
    return check_text(_decode(raw, name), name)
