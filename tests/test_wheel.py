"""The wheel installs anywhere: `check` and `compile` need no GL, no root and no apt.

The fast tests check that the compiler's layers import nothing GL-related and that
`python -m bandlimit` runs. The slow one builds the wheel (`pip wheel --no-deps`; pip's build
isolation fetches the pinned setuptools and wheel), installs it into a fresh virtual environment
with its pinned dependencies from PyPI (or pip's cache), and runs the installed `bandlimit`
with nothing of this checkout on the path; it skips when PyPI cannot be reached.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "bandlimit"
GL_MODULES = ("moderngl", "glcontext", "OpenGL")
# what `check` and `compile` import before any rendering: the layers of DESIGN §2 below render
CORE = ("bandlimit.front.glsl", "bandlimit.ir", "bandlimit.analysis.candidates",
        "bandlimit.rewrite.bandlimit", "bandlimit.back.glsl", "bandlimit.back.targets",
        "bandlimit.compiler", "bandlimit.summary", "bandlimit.cli")


def _run(args: list[str], env: dict[str, str] | None = None,
         cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(args, capture_output=True, text=True, env=env, cwd=cwd, timeout=600)


def test_core_layers_import_no_gl() -> None:
    code = ("import importlib, sys\n"
            f"for m in {CORE!r}: importlib.import_module(m)\n"
            f"print(sorted(m for m in sys.modules if m.split('.')[0] in {GL_MODULES!r}))\n")
    proc = _run([sys.executable, "-c", code], env=os.environ | {"PYTHONPATH": str(ROOT / "src")})
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


def test_python_dash_m_bandlimit() -> None:
    proc = _run([sys.executable, "-m", "bandlimit", "check", "checker2"],
                env=os.environ | {"PYTHONPATH": str(ROOT / "src")})
    assert proc.returncode == 0, proc.stderr
    assert "entry point   shade" in proc.stdout


def package_data() -> set[str]:
    """The files of `src/bandlimit` a wheel must carry besides modules (shaders, helpers, the
    report's page and script)."""
    return {str(p.relative_to(SRC)) for p in SRC.rglob("*")
            if p.is_file() and p.suffix not in (".py", ".pyc") and "__pycache__" not in p.parts}


def build_wheel(out: Path) -> Path:
    """The wheel of a clean copy of the checkout (no build/ or egg-info left in the tree)."""
    tree = out / "tree"
    tree.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, tree / name)
    shutil.copytree(ROOT / "src", tree / "src",
                    ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    proc = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out / "dist"),
                 str(tree)])
    if proc.returncode != 0 and _offline(proc.stderr):
        pytest.skip("PyPI not reachable to fetch the build backend: " + proc.stderr[-200:])
    assert proc.returncode == 0, proc.stderr
    wheels = list((out / "dist").glob("bandlimit-*-py3-none-any.whl"))
    assert len(wheels) == 1
    return wheels[0]


def _offline(stderr: str) -> bool:
    return any(s in stderr for s in ("NewConnectionError", "Temporary failure in name resolution",
                                     "No matching distribution", "Network is unreachable"))


@pytest.mark.slow
def test_wheel_installs_and_compiles_in_a_fresh_venv(tmp_path: Path) -> None:
    wheel = build_wheel(tmp_path)
    env_dir = tmp_path / "fresh"
    venv.EnvBuilder(with_pip=True, clear=True).create(env_dir)
    bin_dir = env_dir / "bin"
    # --no-compile: no bytecode for the dependencies' thousands of modules (scipy, matplotlib),
    # of which the runs below import a few; what is installed is the same
    proc = _run([str(bin_dir / "python"), "-m", "pip", "install", "-q", "--no-compile", str(wheel)])
    if proc.returncode != 0 and _offline(proc.stderr):
        pytest.skip("PyPI not reachable for the pinned dependencies: " + proc.stderr[-200:])
    assert proc.returncode == 0, proc.stderr

    # nothing of the checkout: no PYTHONPATH, run from an empty directory
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    work = tmp_path / "work"
    work.mkdir()
    where = _run([str(bin_dir / "python"), "-c", "import bandlimit; print(bandlimit.__file__)"],
                 env, work)
    assert where.stdout.startswith(str(env_dir)), where.stdout
    check = _run([str(bin_dir / "bandlimit"), "check", "checker2"], env, work)
    assert check.returncode == 0, check.stderr
    here = _run([sys.executable, "-m", "bandlimit", "check", "checker2"],
                os.environ | {"PYTHONPATH": str(ROOT / "src")})
    # the same summary as the checkout's (the first line is the built-in's installed path)
    assert check.stdout.split("ok\n", 1)[1] == here.stdout.split("ok\n", 1)[1]
    compiled = _run([str(bin_dir / "bandlimit"), "compile", "brick", "--no-verify", "-o",
                     "brick_bl.glsl"], env, work)
    assert compiled.returncode == 0, compiled.stderr
    assert "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)" in (work / "brick_bl.glsl").read_text()
    _check_installed_data(bin_dir, env, work)
    _check_without_glslang(bin_dir, env, work)


def _check_installed_data(bin_dir: Path, env: dict[str, str], work: Path) -> None:
    code = ("import pathlib, bandlimit\n"
            "root = pathlib.Path(bandlimit.__file__).parent\n"
            "print('\\n'.join(str(p.relative_to(root)) for p in root.rglob('*') if p.is_file()))\n")
    listed = _run([str(bin_dir / "python"), "-c", code], env, work)
    assert package_data() <= set(listed.stdout.split()), package_data() - set(listed.stdout.split())
    dash_m = _run([str(bin_dir / "python"), "-m", "bandlimit", "--version"], env, work)
    assert dash_m.stdout.startswith("bandlimit "), dash_m.stderr


def _check_without_glslang(bin_dir: Path, env: dict[str, str], work: Path) -> None:
    """glslangValidator is optional for check and compile: a warning says what is skipped;
    the targets through SPIR-V name the package to install."""
    bare = env | {"PATH": str(bin_dir)}
    check = _run([str(bin_dir / "bandlimit"), "check", "checker2"], bare, work)
    assert check.returncode == 0, check.stderr
    assert "glslangValidator not found" in check.stderr and "glslang-tools" in check.stderr
    hlsl = _run([str(bin_dir / "bandlimit"), "compile", "checker2", "--no-verify", "--target",
                 "hlsl", "-o", "c.hlsl"], bare, work)
    assert hlsl.returncode == 2 and "apt-get install glslang-tools" in hlsl.stderr
    assert "Traceback" not in hlsl.stderr
