"""Run Khronos' `glslangValidator` on GLSL text.

Used by the front end (validate the user's wrapped input; `#line` maps its messages back to the
user's lines) and by the back end's tests (every emitted shader must validate).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

_MESSAGE = re.compile(r"^(ERROR|WARNING): (?:(\d+):)?(\d+): (.*)$")


@dataclass(frozen=True, slots=True)
class GlslangMessage:
    severity: str  # "ERROR" or "WARNING"
    source: int  # the source-string number of `#line L S` (0 unless set)
    line: int
    text: str


class GlslangMissing(RuntimeError):
    """glslangValidator is not installed."""


def glslang_path() -> str:
    path = shutil.which("glslangValidator")
    if path is None:
        raise GlslangMissing(
            "glslangValidator not found; on Debian install it with `apt-get install glslang-tools`"
        )
    return path


def validate(source: str, stage: str = "frag") -> list[GlslangMessage]:
    """Compile `source` as one complete shader of `stage`; return its errors and warnings."""
    with tempfile.TemporaryDirectory(prefix="bandlimit-glslang-") as tmp:
        path = Path(tmp) / f"shader.{stage}"
        path.write_text(source, encoding="utf-8")
        proc = subprocess.run(
            [glslang_path(), str(path)], capture_output=True, text=True, timeout=60
        )
    messages = []
    for raw in (proc.stdout + proc.stderr).splitlines():
        m = _MESSAGE.match(raw.strip())
        if m and "compilation terminated" not in m.group(4):
            messages.append(
                GlslangMessage(m.group(1), int(m.group(2) or 0), int(m.group(3)),
                               m.group(4).strip())
            )
    if proc.returncode != 0 and not any(msg.severity == "ERROR" for msg in messages):
        # neither the temporary file's name nor an empty message (a crash) reaches the user
        said = (proc.stdout + proc.stderr).replace(str(path), "").strip()
        messages.append(GlslangMessage("ERROR", 0, 0, said or "glslangValidator failed on this "
                                       f"shader (exit status {proc.returncode}) without a message"))
    return messages


def errors(source: str, stage: str = "frag") -> list[GlslangMessage]:
    return [m for m in validate(source, stage) if m.severity == "ERROR"]
