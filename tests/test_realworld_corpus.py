"""The real-world corpus (`tests/corpus/realworld/`): shaders we did not tune the compiler on.

For every file: its header names the idiom, the entry form and the licence (a third-party
file: the licence file beside it); the front end accepts it; the default `compile_program` output validates with glslangValidator; and the
original and the compiled shader (shade form) render on the plane scene at 16x16 without a
non-finite pixel. Where the compiler is known to fail today the test is a strict xfail naming
the shader, so the fix that makes it pass has to remove it from the lists below.
"""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from test_compile_corpus import standalone

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader, parse_shader
from bandlimit.glslang import errors
from bandlimit.ir import Program
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE

ROOT = Path(__file__).resolve().parents[1]
CORPUS_DIR = ROOT / "tests" / "corpus" / "realworld"
CORPUS = sorted(CORPUS_DIR.glob("*.glsl"))  # ours: MIT, bandlimit authors
THIRDPARTY = sorted((CORPUS_DIR / "thirdparty").glob("*.glsl"))  # others', licence beside each
ALL = CORPUS + THIRDPARTY
LICENCE = "// licence: MIT (bandlimit authors)"
SIZE = 16

# Known failures today (issue 13), by shader name. Strict: a fix that makes one pass fails the
# test until its name is removed here.
# The compiled output has NaN/Inf pixels (train view 0, 16x16): none now (the mod289/permute
# hashes of the simplex and Perlin noises are recognised as hashes and never smoothed inside,
# issue 14 item 4; keep the set for the next one found).
COMPILED_NAN: set[str] = set()
# compile_program raises: none now (value_noise_quintic's IndexError in ir.build.swizzle, a
# swizzle of a broadcast constructor, is fixed; keep the set for the next one found).
COMPILE_CRASH: set[str] = set()


def _known(path: Path, names: set[str], reason: str) -> object:
    marks = [pytest.mark.xfail(strict=True, reason=reason)] if path.stem in names else []
    return pytest.param(path, marks=marks, id=path.stem)


@cache
def _program(path: Path) -> Program:
    return load_shader(path)


def _render(glsl: str) -> np.ndarray:
    return Renderer(glsl, SIZE).render(SCENE.views("train")[0], Sampling())


def test_corpus_is_large_enough() -> None:
    assert len(CORPUS) >= 85, f"only {len(CORPUS)} shaders in {CORPUS_DIR}"
    assert (CORPUS_DIR / "README.md").is_file()
    assert COMPILED_NAN | COMPILE_CRASH <= {p.stem for p in ALL}


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_header_names_idiom_entry_and_licence(path: Path) -> None:
    lines = path.read_text(encoding="utf-8").splitlines()
    assert path.stem == path.stem.lower()
    assert lines[0].startswith(f"// {path.stem}: "), lines[0]
    header = [line for line in lines if line.startswith("//")]
    assert any(line.startswith("// entry: ") for line in header)
    assert LICENCE in header


@pytest.mark.parametrize("path", THIRDPARTY, ids=lambda p: p.stem)
def test_thirdparty_file_names_its_licence(path: Path) -> None:
    header = path.read_text(encoding="utf-8").splitlines()[:3]
    licence = re.search(r"see (LICENSE\.[\w.-]+) beside this file", "\n".join(header))
    assert licence, header
    assert (path.parent / licence.group(1)).is_file()
    assert path.name in (CORPUS_DIR / "README.md").read_text(encoding="utf-8")


@pytest.mark.parametrize("path", ALL, ids=lambda p: p.stem)
def test_front_end_accepts(path: Path) -> None:
    program = _program(path)
    again = parse_shader(path.read_text(encoding="utf-8"), path=str(path))
    assert program.entry.kind in ("shade", "mainImage", "main")
    assert again.entry == program.entry


@pytest.mark.slow
@pytest.mark.parametrize("path", [_known(p, COMPILE_CRASH, "compile raises IndexError")
                                  for p in ALL])
def test_default_compile_validates(path: Path) -> None:
    program = _program(path)
    result = compile_program(program, CompileOptions())
    assert errors(standalone(result.glsl, program, shade_form=False)) == []


@pytest.mark.slow
@pytest.mark.parametrize("path", ALL, ids=lambda p: p.stem)
def test_original_renders_finite(path: Path) -> None:
    image = _render(emit_program(_program(path), EmitOptions(as_kind="shade")))
    assert np.isfinite(image).all(), f"{np.count_nonzero(~np.isfinite(image))} non-finite values"


@pytest.mark.slow
@pytest.mark.parametrize("path", [
    _known(p, COMPILED_NAN, "compiled output has NaN (smoothed mod289/permute hash)")
    if p.stem in COMPILED_NAN else _known(p, COMPILE_CRASH, "compile raises IndexError")
    for p in ALL])  # one known failure per shader at most
def test_compiled_renders_finite(path: Path) -> None:
    image = _render(compile_program(_program(path), CompileOptions(as_shade=True)).glsl)
    assert np.isfinite(image).all(), f"{np.count_nonzero(~np.isfinite(image))} non-finite values"


REPEATED_BL = """
float box(vec2 st, vec2 lo) {
    vec2 bl = step(lo, st);
    return bl.x * bl.y;
}
vec3 shade(vec2 p) { return vec3(box(fract(p), vec2(0.1)) - box(fract(p), vec2(0.3))); }
"""


@pytest.mark.timeout(5, method="signal")  # the namer used to loop forever here
def test_repeated_bl_local_gets_a_name() -> None:
    """The Book of Shaders' rect() names its corner test `bl`; inlined twice, the second can't
    be `bl_1` (the reserved `bl_` prefix), so it becomes `v_bl`."""
    program = parse_shader(REPEATED_BL, path="repeated_bl.glsl")
    text = emit_program(program, EmitOptions(as_kind="shade"))
    assert " bl = " in text and " v_bl = " in text
