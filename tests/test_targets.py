"""The targets through SPIR-V (`back/targets.py`): every Suite A/B shader and a sample of the
real-world corpus compile to all six targets, and each output passes its validator.

SPIR-V, HLSL, MSL and WGSL need glslang-tools, spirv-tools, spirv-cross (Debian) and naga
(crates.io naga-cli); a test whose tools are missing skips and names them (CI installs them:
`.ci/run` runs `BANDLIMIT_TARGETS=1 scripts/setup.sh`). The corpus sample is every fifth file
(22 files); `BANDLIMIT_TARGETS_CORPUS=all` checks every file.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path
from typing import get_args

import pytest

from bandlimit.back.glsl import Target, version_header
from bandlimit.back.targets import (
    TRANSLATED,
    Translation,
    check,
    missing_tools,
    readable_names,
    translations,
    vulkan_fragment,
)
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.glslang import errors
from bandlimit.shaders import SUITE_A, SUITE_B, builtin_path

ROOT = Path(__file__).resolve().parents[1]
CORPUS = sorted((ROOT / "tests" / "corpus" / "realworld").glob("*.glsl"))
SAMPLE = CORPUS if os.environ.get("BANDLIMIT_TARGETS_CORPUS") == "all" else CORPUS[::5]
MISSING = sorted({tool for target in TRANSLATED for tool in missing_tools(target)})
needs_tools = pytest.mark.skipif(bool(MISSING), reason=f"not installed: {', '.join(MISSING)}")


def builtin(name: str) -> Path:
    path = builtin_path(name)
    assert path is not None
    return path


def glsl_fragment(text: str, dialect: Target) -> str:
    """The `shade_bl` form in `dialect` completed into a fragment shader for glslang."""
    ret = re.search(r"^(\w+) shade_bl\(vec2 p\) \{", text, re.MULTILINE)
    assert ret is not None
    value = {"float": "vec4(vec3(v), 1.0)", "vec3": "vec4(v, 1.0)"}.get(ret.group(1), "v")
    return (version_header(dialect, samplers=True) + text + "\nout vec4 bl_out;\n"
            f"void main() {{ {ret.group(1)} v = shade_bl(gl_FragCoord.xy); bl_out = {value}; }}\n")


def all_targets(path: Path) -> dict[str, Translation]:
    """The GLSL outputs (both dialects, checked by glslang) and the four translations."""
    program = load_shader(path)
    glsl = {dialect: compile_program(program, CompileOptions(target=dialect, as_shade=True)).glsl
            for dialect in get_args(Target)}
    for dialect, text in glsl.items():
        assert errors(glsl_fragment(text, dialect)) == [], (path.name, dialect)
    return translations(glsl["glsl330"], TRANSLATED, validate=False)


def assert_valid(outputs: dict[str, Translation], name: str) -> None:
    for target, output in outputs.items():
        assert check(output) == [], (name, target)
        if target != "spirv":
            assert re.search(r"\bshade_bl\(", output.text), (name, target)


@needs_tools
@pytest.mark.parametrize("name", SUITE_A + SUITE_B)
def test_suite_shader_compiles_to_every_target(name: str) -> None:
    assert_valid(all_targets(builtin(name)), name)


@needs_tools
@pytest.mark.parametrize("path", SAMPLE, ids=[p.stem for p in SAMPLE])
def test_corpus_shader_compiles_to_every_target(path: Path) -> None:
    assert_valid(all_targets(path), path.stem)


@needs_tools
def test_entry_points_keep_readable_names() -> None:
    out = all_targets(builtin("checker2"))
    # HLSL and MSL by value; naga passes SPIR-V's function parameters as pointers
    assert "float3 shade_bl(float2 p, float2 dpdx, float2 dpdy)" in out["hlsl"].text
    assert "float3 shade_bl_screen(float2 p)" in out["hlsl"].text
    assert re.search(r"float3 shade_bl\(thread const float2& p,", out["msl"].text)
    assert re.search(r"fn shade_bl\(p\w*: ptr<function, vec2<f32>>, dpdx\w*: ptr<function",
                     out["wgsl"].text)
    assert "u0028" not in out["wgsl"].text  # no mangled `shade_bl(vf2;...` left anywhere
    assert out["spirv"].data[:4] == bytes.fromhex("03022307")  # the SPIR-V magic, little-endian


@needs_tools
def test_uniforms_and_textures_cross_over() -> None:
    """brick's sampler2D becomes a texture and a sampler; a uniform goes into the `bl` block."""
    out = all_targets(builtin("brick"))
    assert "var bricks_random: texture_2d<f32>;" in out["wgsl"].text
    assert "textureSampleGrad(bricks_random, bl_bricks_random_sampler" in out["wgsl"].text
    assert "Texture2D<float4> bricks_random" in out["hlsl"].text
    corpus = next(p for p in CORPUS if "uniform vec2 u_resolution;" in p.read_text())
    wgsl = all_targets(corpus)["wgsl"].text
    assert re.search(r"var<uniform> bl: BandlimitUniforms;", wgsl)
    assert "bl.u_resolution" in wgsl


@needs_tools
def test_invalid_output_is_reported() -> None:
    """The validators can fail: broken WGSL and HLSL are rejected, and so is a lost entry."""
    assert check(Translation("wgsl", "fn shade_bl() -> i32 { return 1.0; }\n"))
    assert check(Translation("hlsl", "float3 shade_bl(float2 p) { return p; \n"))
    assert check(Translation("msl", "float3 shade(float2 p);\n")) == [
        "the entry point shade_bl is missing"]
    assert check(Translation("spirv", b"\x03\x02\x23\x07not a module"))


def test_vulkan_fragment_splits_samplers() -> None:
    glsl = ("uniform sampler2D tex;\nuniform float k;\n"
            "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) { return texture(tex, p).rgb * k; }\n"
            "vec3 shade_bl(vec2 p) {\n    return shade_bl(p, dFdx(p), dFdy(p));\n}\n")
    text = vulkan_fragment(glsl)
    assert text.startswith("#version 450\n")
    assert "layout(binding = 1) uniform texture2D tex;" in text
    assert "layout(binding = 2) uniform sampler bl_tex_sampler;" in text
    assert "texture(sampler2D(tex, bl_tex_sampler), p)" in text
    assert "bl_color = vec4(shade_bl(bl_p), 1.0);" in text
    with pytest.raises(ValueError, match="as_shade"):
        vulkan_fragment("vec3 shade(vec2 p) { return vec3(p, 0.0); }\n")


def test_readable_names_rewrites_only_debug_names() -> None:
    asm = ('OpName %4 "main"\nOpName %9 "shade_bl(vf2;vf2;vf2;"\nOpName %12 "shade_bl(vf2;"\n'
           'OpName %20 "bl_fract(f1;f1;"\nOpName %21 "bl_fract(vf2;vf2;"\n'
           'OpName %30 "bl_maxc(vf2;"\nOpName %40 "BandlimitUniforms"\nOpName %42 ""\n'
           "%41 = OpTypePointer Uniform %40\n%42 = OpVariable %41 Uniform\n")
    names = re.findall(r'"([^"]*)"', readable_names(asm))
    assert names == ["main", "shade_bl", "shade_bl_screen", "bl_fract_f1_f1", "bl_fract_vf2_vf2",
                     "bl_maxc", "BandlimitUniforms", "bl"]


def test_unknown_target_is_an_error() -> None:
    with pytest.raises(ValueError, match="unknown target"):
        translations("", ["dxil"])


@needs_tools
def test_cli_writes_binary_and_text_targets(tmp_path: Path) -> None:
    for target in ("spirv", "hlsl"):
        out = tmp_path / f"checker2.{target}"
        proc = subprocess.run([sys.executable, "-m", "bandlimit", "compile", "checker2",
                               "--no-verify", "--target", target, "-o", str(out)],
                              capture_output=True, text=True, env=_env())
        assert proc.returncode == 0, proc.stderr
        assert out.stat().st_size > 1000


def test_cli_names_the_missing_tool(tmp_path: Path) -> None:
    """Without the tools on PATH: exit 2 and the package to install, no traceback."""
    env = _env() | {"PATH": str(Path(sys.executable).parent)}  # python only
    proc = subprocess.run([sys.executable, "-m", "bandlimit", "compile", "checker2", "--no-verify",
                           "--target", "hlsl", "-o", str(tmp_path / "c.hlsl")],
                          capture_output=True, text=True, env=env)
    assert proc.returncode == 2
    assert "--target hlsl needs `glslangValidator`" in proc.stderr
    assert "apt-get install glslang-tools" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "c.hlsl").exists()


def _env() -> dict[str, str]:
    return os.environ | {"PYTHONPATH": str(ROOT / "src")}


@needs_tools
def test_readme_examples_use_the_outputs(tmp_path: Path) -> None:
    """The README's Unity/Unreal HLSL and WebGPU WGSL snippets compile against checker2's output."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    hlsl_use = re.search(r"^```hlsl\n(.*?)^```$", readme, re.MULTILINE | re.DOTALL)
    wgsl_use = re.search(r"^```wgsl\n(.*?)^```$", readme, re.MULTILINE | re.DOTALL)
    assert hlsl_use and wgsl_use
    out = all_targets(builtin("checker2"))
    (tmp_path / "checker2_bl.hlsl").write_text(out["hlsl"].text)
    (tmp_path / "use.frag.hlsl").write_text(hlsl_use.group(1))
    proc = subprocess.run(["glslangValidator", "-V", "-D", "-S", "frag", "-e", "frag", "-o",
                           "use.spv", "use.frag.hlsl"], capture_output=True, text=True,
                          cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert check(Translation("wgsl", out["wgsl"].text + "\n" + wgsl_use.group(1))) == []
