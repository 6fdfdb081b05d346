"""Reading input files with a size cap, and writing outputs atomically.

Outputs are written to a temporary file beside the target and renamed into place, so an
interrupted or failed run never leaves a half-written file, and a failed run leaves an
existing output untouched. Only a new path or an existing regular, writable file is ever
replaced: a device node, FIFO, socket or read-only file named as an output is refused (a
rename would put a regular file in its place). Writing over one of the command's own inputs,
or into a directory the command reads, is refused. `-` as an output is standard output.

Inputs are read through `read_bounded`: at most `limit + 1` bytes, so a pipe, `/dev/stdin`
or `/dev/zero` cannot make a command read without end, and a FIFO that nobody writes to
gives up after a timeout instead of blocking forever.
"""

from __future__ import annotations

import errno
import os
import select
import stat
import sys
import tempfile
import time
from collections.abc import Iterable
from pathlib import Path

from bandlimit.diagnostics import BandlimitError, Diagnostic

STDOUT = "-"  # the output name that means standard output
READ_TIMEOUT_S = 5.0  # how long a pipe or FIFO may stay silent before a read gives up
_CHUNK = 1 << 16

PathLike = str | os.PathLike[str]


def _refuse(message: str, path: PathLike, hint: str | None = None) -> BandlimitError:
    return BandlimitError([Diagnostic(message, path=str(path), hint=hint)])


# -- reading --------------------------------------------------------------------------------

def read_bounded(path: PathLike, limit: int, timeout_s: float | None = None) -> bytes:
    """The bytes of `path`, at most `limit + 1` of them (more than `limit` means too large).

    A regular file is read directly; anything else (a pipe, FIFO, terminal or device) is
    opened without blocking and read while data arrives, giving up with `TimeoutError` after
    `timeout_s` (default `READ_TIMEOUT_S`) seconds without any. A directory raises
    `IsADirectoryError`."""
    st = os.stat(path)
    if stat.S_ISDIR(st.st_mode):
        raise IsADirectoryError(errno.EISDIR, "is a directory", str(path))
    if stat.S_ISREG(st.st_mode):
        with open(path, "rb") as fh:
            return fh.read(limit + 1)
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    try:
        return _read_stream(fd, limit, READ_TIMEOUT_S if timeout_s is None else timeout_s,
                            str(path))
    finally:
        os.close(fd)


def _read_stream(fd: int, limit: int, timeout_s: float, name: str) -> bytes:
    chunks: list[bytes] = []
    size = 0
    deadline = time.monotonic() + timeout_s
    while size <= limit:
        left = deadline - time.monotonic()
        ready, _, _ = select.select([fd], [], [], max(left, 0.0))
        if not ready:
            raise TimeoutError(errno.ETIMEDOUT, f"no data for {timeout_s:g} s", name)
        try:
            chunk = os.read(fd, min(_CHUNK, limit + 1 - size))
        except BlockingIOError:  # woken without data (a writer came and went)
            continue
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
        deadline = time.monotonic() + timeout_s
    return b"".join(chunks)


# -- writing --------------------------------------------------------------------------------

def _is_inside(path: Path, directory: Path) -> bool:
    return path == directory or directory in path.parents


def check_output_path(output: PathLike, inputs: Iterable[PathLike] = (),
                      input_dirs: Iterable[PathLike] = ()) -> Path:
    """Refuse an output path that is one of `inputs`, lies inside one of `input_dirs`, is a
    directory, or exists as anything but a regular file this process may write."""
    if str(output) == STDOUT:
        return Path(STDOUT)
    out = Path(output)
    if str(output).endswith(("/", os.sep)) and not out.is_dir():
        raise _refuse("the output path ends with '/' but names no directory", output,
                      "name the file to write, e.g. out/shader_bl.glsl")
    target = out.resolve()
    for inp in inputs:
        if out.exists() and Path(inp).exists() and target == Path(inp).resolve():
            raise _refuse("the output file is the input file; refusing to overwrite it", out,
                          "choose another name with -o, e.g. shader_bl.glsl")
    for directory in input_dirs:
        if _is_inside(target, Path(directory).resolve()):
            raise _refuse(f"the output is inside {directory}, which this command reads; "
                          "refusing to write there", out, "write the output somewhere else")
    if out.is_dir():
        raise _refuse("the output path is a directory", out, "name a file inside it")
    _check_replaceable(out)
    return out


def _check_replaceable(out: Path) -> None:
    """Refuse to replace anything but a regular file that is writable (by its mode bits too:
    root may write anything, but a 0444 file says "do not change me")."""
    try:
        st = out.stat()
    except FileNotFoundError:
        return
    except OSError as exc:
        raise _refuse(f"cannot use the output path: {exc.strerror}", out) from None
    if not stat.S_ISREG(st.st_mode):
        raise _refuse("the output exists and is not a regular file (a device, FIFO or "
                      "socket); refusing to replace it", out, "name a regular file or a new path")
    if not st.st_mode & 0o222 or not os.access(out, os.W_OK):
        raise _refuse("the output file is read-only; refusing to replace it", out,
                      "make it writable (chmod u+w) or choose another name")


def _write_stdout(raw: bytes) -> Path:
    sys.stdout.flush()
    sys.stdout.buffer.write(raw)
    sys.stdout.buffer.flush()
    return Path(STDOUT)


def write_atomic(output: PathLike, data: str | bytes, inputs: Iterable[PathLike] = (),
                 input_dirs: Iterable[PathLike] = ()) -> Path:
    """Write `data` to `output` atomically (never over one of `inputs`, nor inside one of
    `input_dirs`); `-` writes it to standard output. An OS error is a diagnostic that names
    the output (not the temporary file)."""
    out = check_output_path(output, inputs, input_dirs)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    if str(out) == STDOUT:
        return _write_stdout(raw)
    try:
        _write_replace(out, raw)
    except OSError as exc:
        raise _refuse(f"cannot write the output: {exc.strerror or exc}", out,
                      "check that its directory exists, is writable and has free space"
                      ) from None
    return out


def _write_replace(out: Path, raw: bytes) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent)
    try:
        # mkstemp makes the file private (0600); give it the mode a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as fh:
            fh.write(raw)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
