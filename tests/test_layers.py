"""The layers of DESIGN §2 are one-way: every import in `src/bandlimit` is checked against them.

    front/glsl → ir ← analysis, rewrite → back/glsl → render → search → bench/report → cli

A module belongs to the layer of its package (`bandlimit.render.wrapper` → render). It may
import its own layer and the layers this table allows, nothing else (function-level imports
count too). `docs/layers.md` explains each row.

    layer     modules                                            may import
    util      bandlimit (the root: __version__), defaults,       util
              diagnostics, files, glslang, shaders, shadertoy,
              textures
    ir        ir                                                 util
    front     front                                              ir, util
    analysis  analysis                                           ir, util
    rewrite   rewrite                                            analysis, ir, util
    back      back                                               ir, util
    compiler  compiler, sources, summary                         front, analysis, rewrite, back, ir, util
    render    render                                             compiler, back, ir, util
    search    search                                             render, compiler, rewrite, analysis,
                                                                 back, ir, util
    bench     bench                                              search, render, compiler, front,
                                                                 rewrite, back, ir, util
    report    report                                             render, compiler, front, back, util
    cli       cli                                                bench, report, search, render,
                                                                 compiler, front, back, util

Besides the direction, the table names the narrower interfaces DESIGN asks for: the renderer
draws GLSL text and never parses it (no front end: a file becomes text in `sources`, at the
compiler's layer); the CLI is thin (parse, call one library function, print), so it reaches
no analysis, IR or rewrite module — `summary` and `compiler` are its doors; bench and report
are siblings and import neither each other nor anything above. And no module imports a
private name (`_x`) from another layer's package.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parent.parent / "src" / "bandlimit"

UTIL = ("bandlimit", "bandlimit.defaults", "bandlimit.diagnostics", "bandlimit.files",
        "bandlimit.glslang", "bandlimit.shaders", "bandlimit.shadertoy", "bandlimit.stages",
        "bandlimit.textures")
LAYER_OF_PACKAGE = {
    "bandlimit.ir": "ir", "bandlimit.front": "front", "bandlimit.analysis": "analysis",
    "bandlimit.rewrite": "rewrite", "bandlimit.back": "back", "bandlimit.compiler": "compiler",
    "bandlimit.sources": "compiler", "bandlimit.summary": "compiler", "bandlimit.render": "render",
    "bandlimit.search": "search", "bandlimit.bench": "bench", "bandlimit.report": "report",
    "bandlimit.cli": "cli", "bandlimit.__main__": "cli", **{name: "util" for name in UTIL},
}
ALLOWED = {
    "util": {"util"},
    "ir": {"util"},
    "front": {"ir", "util"},
    "analysis": {"ir", "util"},
    "rewrite": {"analysis", "ir", "util"},
    "back": {"ir", "util"},
    "compiler": {"front", "analysis", "rewrite", "back", "ir", "util"},
    "render": {"compiler", "back", "ir", "util"},
    "search": {"render", "compiler", "rewrite", "analysis", "back", "ir", "util"},
    "bench": {"search", "render", "compiler", "front", "rewrite", "back", "ir", "util"},
    "report": {"render", "compiler", "front", "back", "util"},
    "cli": {"bench", "report", "search", "render", "compiler", "front", "back", "util"},
}


def layer_of(module: str) -> str:
    """The layer of a dotted module name: its longest listed prefix."""
    parts = module.split(".")
    for k in range(len(parts), 0, -1):
        layer = LAYER_OF_PACKAGE.get(".".join(parts[:k]))
        if layer is not None:
            return layer
    raise AssertionError(f"{module} is in no layer: add it to the table in {__file__}")


def module_name(path: Path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path, text: str) -> list[tuple[int, str, list[str]]]:
    """(line, imported module, imported names) of every package import in `text`, the source
    of `path` (relative imports resolve against its package)."""
    module = module_name(path)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(text, str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name, []) for a in node.names if a.name.split(".")[0] == "bandlimit"]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] == "bandlimit":
                found.append((node.lineno, target, [a.name for a in node.names]))
    return found


def top_package(module: str) -> str:
    return ".".join(module.split(".")[:2])


def violations(path: Path, text: str | None = None) -> list[str]:
    """Every import of `path` (or of `text` as if it were `path`) that breaks a rule."""
    module = module_name(path)
    layer = layer_of(module)
    out = []
    source = path.read_text(encoding="utf-8") if text is None else text
    for line, target, names in imports(path, source):
        # `from bandlimit.x import y` may import the submodule bandlimit.x.y
        for name in names or [""]:
            full = f"{target}.{name}" if name and f"{target}.{name}" in LAYER_OF_PACKAGE else target
            other = layer_of(full)
            if other != layer and other not in ALLOWED[layer]:
                out.append(f"{path.relative_to(SRC.parent)}:{line}: {layer} imports {full} ({other})")
            private = name.startswith("_") and not name.startswith("__")
            if private and top_package(target) != top_package(module):
                out.append(f"{path.relative_to(SRC.parent)}:{line}: {module} imports the private "
                           f"{target}.{name} of another package")
    return out


MODULES = sorted(SRC.rglob("*.py"))


def test_every_module_is_in_a_layer() -> None:
    assert MODULES
    for path in MODULES:
        layer_of(module_name(path))


def test_the_table_only_points_down() -> None:
    """No two layers may import each other: the allowed graph has no cycle."""
    def reaches(start: str, goal: str, seen: frozenset[str] = frozenset()) -> bool:
        return any(n == goal or (n not in seen and reaches(n, goal, seen | {n}))
                   for n in ALLOWED[start] - {start})
    assert not [layer for layer in ALLOWED if reaches(layer, layer)]


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_imports_follow_the_layers(path: Path) -> None:
    assert violations(path) == []


def test_wrong_imports_are_caught() -> None:
    """The check itself: an upward import, a skip the table forbids, a relative import that
    climbs out of its layer, and a private name of another package are each reported."""
    upward = "def f() -> None:\n    from bandlimit.render.scene import SCENE\n"
    assert violations(SRC / "ir" / "fake.py", upward) == [
        "bandlimit/ir/fake.py:2: ir imports bandlimit.render.scene (render)"]
    assert violations(SRC / "render" / "fake.py", "from bandlimit.front.glsl import load_shader\n")
    assert violations(SRC / "cli" / "fake.py", "from bandlimit.ir import topological\n")
    assert violations(SRC / "analysis" / "fake.py", "from ..rewrite import rules\n")
    assert violations(SRC / "analysis" / "fake.py", "from . import ranges\n") == []
    private = violations(SRC / "report" / "fake.py", "from bandlimit.render.sampling import _KIND_IDS\n")
    assert private == ["bandlimit/report/fake.py:1: bandlimit.report.fake imports the private "
                       "bandlimit.render.sampling._KIND_IDS of another package"]
