"""The compiler's named pipeline stages, each with a dump (`bandlimit compile --dump STAGE`).

Here, import-free, so the CLI can list them without importing the compiler.
"""

from __future__ import annotations

from typing import Literal

Stage = Literal["sites", "footprints", "ir", "bl-ir"]
STAGES: tuple[Stage, ...] = ("sites", "footprints", "ir", "bl-ir")
