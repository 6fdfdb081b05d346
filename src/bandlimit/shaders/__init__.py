"""The built-in shaders (the paper's Table 2 suite and its listings), shipped as GLSL files."""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def builtin_names() -> list[str]:
    return sorted(p.name[:-5] for p in resources.files(__name__).iterdir() if p.name.endswith(".glsl"))


def builtin_path(name: str) -> Path | None:
    """The file of built-in shader `name` (`checker2`), or None if there is none."""
    path = Path(str(resources.files(__name__).joinpath(f"{name}.glsl")))
    return path if path.is_file() else None
