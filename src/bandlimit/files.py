"""Reading shader files and writing outputs atomically.

Outputs are written to a temporary file beside the target and renamed into place, so an
interrupted or failed run never leaves a half-written file, and a failed run leaves an
existing output untouched. Writing over one of the command's own inputs is refused.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from bandlimit.diagnostics import BandlimitError, Diagnostic


def check_output_path(output: str | os.PathLike[str],
                      inputs: Iterable[str | os.PathLike[str]] = ()) -> Path:
    """Refuse an output path that is one of the inputs or a directory."""
    out = Path(output)
    for inp in inputs:
        if out.exists() and Path(inp).exists() and out.resolve() == Path(inp).resolve():
            raise BandlimitError([Diagnostic(
                "the output file is the input file; refusing to overwrite it", path=str(out),
                hint="choose another name with -o, e.g. shader_bl.glsl")])
    if out.is_dir():
        raise BandlimitError([Diagnostic("the output path is a directory", path=str(out))])
    return out


def write_atomic(output: str | os.PathLike[str], data: str | bytes,
                 inputs: Iterable[str | os.PathLike[str]] = ()) -> Path:
    """Write `data` to `output` atomically (never over one of `inputs`)."""
    out = check_output_path(output, inputs)
    out.parent.mkdir(parents=True, exist_ok=True)
    raw = data.encode("utf-8") if isinstance(data, str) else data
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
    return out
