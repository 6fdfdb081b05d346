"""The targets beyond GLSL, through SPIR-V with existing translators (no emitter of our own).

    band-limited GLSL (`shade_bl` form) → Vulkan fragment shader → SPIR-V (glslangValidator -V)
        → HLSL, MSL (spirv-cross)        → WGSL (naga)

The GLSL back end's `shade_bl` form (`CompileOptions(as_shade=True)`) is wrapped in a
`#version 450` fragment shader whose `main` reads `p` from input location 0 and writes the
colour to output location 0. Its loose uniforms go into one uniform block (glslang's relaxed
Vulkan rules, `-R`), `BandlimitUniforms` at set 0, binding 0, whose instance is named `bl`;
each `sampler2D` becomes a `texture2D` plus a `sampler` (WebGPU, and so naga, has no combined
image samplers), bound in declaration order after it.

Readable names: glslang names each SPIR-V function by its signature (`shade_bl(vf2;vf2;vf2;`),
which naga would keep (`shade_bl_u0028_vf2...`). `readable_names` rewrites those debug names
(OpName, which no semantics reads): the explicit-footprint entry is `shade_bl`, the one that
takes its footprint from screen derivatives `shade_bl_screen`, other overloads get their
signature as a suffix (`bl_fract_vf2_vf2`).

Each output is validated where a validator exists: SPIR-V by `spirv-val`, WGSL by naga's
validator (and Tint's, when a `tint` is on PATH), HLSL by glslang's HLSL front end parsing it
back to SPIR-V. No MSL validator runs here (Apple's `metal` compiler); spirv-cross's MSL is
checked for the entry point only.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import takewhile
from pathlib import Path
from typing import Literal, get_args

from bandlimit.diagnostics import BandlimitError, Diagnostic

TranslatedTarget = Literal["spirv", "hlsl", "msl", "wgsl"]
TRANSLATED: tuple[str, ...] = get_args(TranslatedTarget)

# Each tool and where it comes from (the hint of its diagnostic when it is missing).
PACKAGES: dict[str, str] = {
    "glslangValidator": "the Debian package glslang-tools (`apt-get install glslang-tools`)",
    "spirv-val": "the Debian package spirv-tools (`apt-get install spirv-tools`)",
    "spirv-dis": "the Debian package spirv-tools (`apt-get install spirv-tools`)",
    "spirv-as": "the Debian package spirv-tools (`apt-get install spirv-tools`)",
    "spirv-cross": "the Debian package spirv-cross (`apt-get install spirv-cross`)",
    "naga": "naga-cli from crates.io: `cargo install --locked naga-cli --version 30.0.1`",
}
SETUP_HINT = "in a checkout `BANDLIMIT_TARGETS=1 bash scripts/setup.sh` installs them all"

# Per target: the tools that translate to it and the ones that validate the result.
TOOLS: dict[str, tuple[str, ...]] = {
    "spirv": ("glslangValidator", "spirv-dis", "spirv-as", "spirv-val"),
    "hlsl": ("glslangValidator", "spirv-dis", "spirv-as", "spirv-val", "spirv-cross"),
    "msl": ("glslangValidator", "spirv-dis", "spirv-as", "spirv-val", "spirv-cross"),
    "wgsl": ("glslangValidator", "spirv-dis", "spirv-as", "spirv-val", "naga"),
}

BLOCK, INSTANCE = "BandlimitUniforms", "bl"
ENTRY_NAMES = {"shade_bl(vf2;vf2;vf2;": "shade_bl", "shade_bl(vf2;": "shade_bl_screen"}
_SHADE = re.compile(r"^(\w+) shade_bl\(vec2 \w+\) \{", re.MULTILINE)
_SAMPLER = re.compile(r"^uniform sampler2D (\w+);$", re.MULTILINE)
_OPNAME = re.compile(r'^(\s*OpName (%\d+) )"([^"]*)"$', re.MULTILINE)
_COLOR = {"float": "vec4(vec3({}), 1.0)", "vec3": "vec4({}, 1.0)", "vec4": "{}"}


@dataclass(frozen=True)
class Translation:
    """One target's output: text, or the SPIR-V module's bytes."""

    target: str
    data: str | bytes

    @property
    def text(self) -> str:
        return self.data if isinstance(self.data, str) else ""


def tool(name: str, target: str) -> str:
    """The path of `name`, or a diagnostic naming what to install."""
    path = shutil.which(name)
    if path is None:
        raise BandlimitError([Diagnostic(
            f"--target {target} needs `{name}`, which is not installed", path="<target>",
            hint=f"install {PACKAGES[name]}; {SETUP_HINT}")])
    return path


def missing_tools(target: str) -> list[str]:
    """The tools of `target` not on PATH (tests skip on these)."""
    return [name for name in TOOLS[target] if shutil.which(name) is None]


def _run(args: Sequence[str], what: str, cwd: Path) -> str:
    proc = subprocess.run(list(args), capture_output=True, text=True, timeout=120, cwd=cwd)
    if proc.returncode != 0:
        detail = (proc.stdout + proc.stderr).strip().splitlines()
        raise BandlimitError([Diagnostic(
            f"{what} failed: " + "; ".join(detail[-6:]), path="<target>",
            hint="the band-limited GLSL is valid; this is a bug in bandlimit or the translator")])
    return proc.stdout


def vulkan_fragment(glsl: str) -> str:
    """The `shade_bl` form `glsl` as a complete Vulkan GLSL fragment shader (see the module
    docstring: one uniform block, separate textures and samplers, `p` at location 0)."""
    shade = _SHADE.search(glsl)
    if shade is None and re.search(r"^\w+ shade_bl\([^)]*\) \{", glsl, re.MULTILINE):
        raise BandlimitError([Diagnostic(  # over varyings or a vec3 point (docs/frontend.md)
            "the targets beyond GLSL take shaders over one vec2 coordinate; this one reads "
            "in/varying inputs or a vec3 point", path="<target>",
            hint="compile it for --target glsl330 or es300")])
    if shade is None:
        raise ValueError("not the shade_bl form: compile with CompileOptions(as_shade=True)")
    samplers = _SAMPLER.findall(glsl)
    lines = []
    for line in glsl.splitlines():
        declared = _SAMPLER.match(line)
        if declared:
            binding = 1 + 2 * samplers.index(declared.group(1))  # the block has binding 0
            name = declared.group(1)
            lines.append(f"layout(binding = {binding}) uniform texture2D {name};")
            lines.append(f"layout(binding = {binding + 1}) uniform sampler bl_{name}_sampler;")
            continue
        for name in samplers:  # a texture call's argument: the pair, combined where it is used
            line = re.sub(rf"(?<![.\w]){name}\b", f"sampler2D({name}, bl_{name}_sampler)", line)
        lines.append(line)
    color = _COLOR[shade.group(1)].format("shade_bl(bl_p)")
    return ("#version 450\n" + "\n".join(lines) + "\n\n"
            "layout(location = 0) in vec2 bl_p;\n"
            "layout(location = 0) out vec4 bl_color;\n\n"
            f"void main() {{\n    bl_color = {color};\n}}\n")


def readable_names(asm: str) -> str:
    """SPIR-V assembly (`spirv-dis --raw-id`) with glslang's signature-mangled function names
    made readable and the uniform block's instance named `bl` (debug names only)."""
    mangled = [m.group(3) for m in _OPNAME.finditer(asm) if "(" in m.group(3)]
    bases: dict[str, int] = {}
    for name in mangled:
        base = name.partition("(")[0]
        bases[base] = bases.get(base, 0) + 1
    instance = _block_instance(asm)

    def rename(m: re.Match[str]) -> str:
        head, ident, name = m.groups()
        if ident == instance:
            return f'{head}"{INSTANCE}"'
        if "(" not in name:
            return m.group(0)
        base, _, signature = name.partition("(")
        if name in ENTRY_NAMES:
            return f'{head}"{ENTRY_NAMES[name]}"'
        if bases[base] == 1:
            return f'{head}"{base}"'
        suffix = "_".join(re.sub(r"\W", "_", part) for part in signature.split(";") if part)
        return f'{head}"{base}_{suffix}"' if suffix else f'{head}"{base}"'

    return _OPNAME.sub(rename, asm)


def _block_instance(asm: str) -> str | None:
    """The id of the variable of type `BandlimitUniforms` (glslang leaves it unnamed)."""
    block = re.search(rf'^\s*OpName (%\d+) "{BLOCK}"$', asm, re.MULTILINE)
    if block is None:
        return None
    pointer = re.search(rf"^\s*(%\d+) = OpTypePointer Uniform {block.group(1)}$", asm,
                        re.MULTILINE)
    if pointer is None:
        return None
    variable = re.search(rf"^\s*(%\d+) = OpVariable {pointer.group(1)} Uniform$", asm,
                         re.MULTILINE)
    return variable.group(1) if variable else None


def spirv_module(glsl: str, work: Path, target: str = "spirv") -> Path:
    """The SPIR-V module of `glsl` (the `shade_bl` form), validated, with readable names."""
    (work / "shader.frag").write_text(vulkan_fragment(glsl), encoding="utf-8")
    _run([tool("glslangValidator", target), "-V", "-R", "--aml", "--sdub", BLOCK, "0", "0",
          "-o", "raw.spv", "shader.frag"], "glslangValidator -V (GLSL → SPIR-V)", work)
    asm = _run([tool("spirv-dis", target), "--raw-id", "raw.spv"], "spirv-dis", work)
    version = re.search(r"^; Version: (\d+)\.(\d+)$", asm, re.MULTILINE)
    env = f"spv{version.group(1)}.{version.group(2)}" if version else "spv1.0"
    (work / "named.spvasm").write_text(readable_names(asm), encoding="utf-8")
    _run([tool("spirv-as", target), "--target-env", env, "-o", "shader.spv", "named.spvasm"],
         "spirv-as", work)
    _run([tool("spirv-val", target), "shader.spv"], "spirv-val (SPIR-V validator)", work)
    return work / "shader.spv"


def translate(glsl: str, target: str, validate: bool = True) -> Translation:
    """The band-limited `glsl` (the `shade_bl` form) in `target`, validated where a validator
    exists (`validate=False` skips the output's validators; SPIR-V is always validated)."""
    return translations(glsl, [target], validate)[target]


def translations(glsl: str, targets: Sequence[str],
                 validate: bool = True) -> dict[str, Translation]:
    """`translate` to each of `targets`, from one SPIR-V module."""
    unknown = [t for t in targets if t not in TRANSLATED]
    if unknown:
        raise ValueError(f"unknown target {unknown[0]!r}; expected one of {', '.join(TRANSLATED)}")
    out: dict[str, Translation] = {}
    with tempfile.TemporaryDirectory(prefix="bandlimit-target-") as tmp:
        work = Path(tmp)
        spv = spirv_module(glsl, work, targets[0])
        for target in targets:
            if target == "spirv":
                out[target] = Translation(target, spv.read_bytes())
            else:
                text = _cross(spv, target, work)
                out[target] = Translation(target, _provenance(glsl, target) + text)
    if validate:
        errors = [(t, e) for t, result in out.items() for e in check(result)]
        if errors:
            raise BandlimitError([Diagnostic(f"the {t.upper()} output is invalid: {e}",
                                             path="<target>") for t, e in errors])
    return out


def _cross(spv: Path, target: str, work: Path) -> str:
    """The text of the SPIR-V module `spv` in `target` (naga for WGSL, else spirv-cross)."""
    if target == "wgsl":
        _run([tool("naga", target), spv.name, "shader.wgsl"], "naga (SPIR-V → WGSL)", work)
        return (work / "shader.wgsl").read_text(encoding="utf-8")
    flags = ["--hlsl", "--shader-model", "50"] if target == "hlsl" else ["--msl"]
    return _run([tool("spirv-cross", target), spv.name, *flags],
                f"spirv-cross (SPIR-V → {target.upper()})", work)


def _provenance(glsl: str, target: str) -> str:
    """The GLSL output's header comment, and how the text was made."""
    head = list(takewhile(lambda line: line.startswith("//"), glsl.splitlines()))
    via = "naga" if target == "wgsl" else "spirv-cross"
    return "\n".join(head + [f"// {target.upper()} translated from that GLSL: glslangValidator -V "
                             f"(SPIR-V), then {via}. Entry: shade_bl(p, dpdx, dpdy)."]) + "\n\n"


def check(translation: Translation) -> list[str]:
    """The validators' errors for `translation` (empty: valid, or no validator exists)."""
    target, data = translation.target, translation.data
    suffix = {"spirv": ".spv", "hlsl": ".frag.hlsl", "msl": ".metal", "wgsl": ".wgsl"}[target]
    with tempfile.TemporaryDirectory(prefix="bandlimit-check-") as tmp:
        work = Path(tmp)
        path = work / f"shader{suffix}"
        path.write_bytes(data if isinstance(data, bytes) else data.encode("utf-8"))
        commands = _validators(target, path.name)
        errors = []
        for what, args in commands:
            proc = subprocess.run(args, capture_output=True, text=True, timeout=120, cwd=work)
            if proc.returncode != 0:
                errors.append(f"{what}: " + (proc.stdout + proc.stderr).strip())
    if target != "spirv" and "shade_bl(" not in translation.text:
        errors.append("the entry point shade_bl is missing")
    return errors


def _validators(target: str, name: str) -> list[tuple[str, list[str]]]:
    """Each validator of `target` as (name, command line); Tint only when it is on PATH."""
    if target == "spirv":
        return [("spirv-val", [tool("spirv-val", target), name])]
    if target == "hlsl":  # glslang's HLSL front end: parse and compile it back to SPIR-V
        return [("glslangValidator -D", [tool("glslangValidator", target), "-V", "-D", "-S",
                                         "frag", "-e", "main", "-o", "back.spv", name])]
    if target == "wgsl":
        found = [("naga", [tool("naga", target), name])]
        tint = shutil.which("tint")
        if tint:
            found.append(("tint", [tint, "--format", "wgsl", "-o", "tint.wgsl", name]))
        return found
    return []  # MSL: Apple's metal compiler is the only validator
