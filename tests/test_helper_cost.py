"""Static cost of the cheap helpers: SPIR-V instructions on the heaviest path of one call.

Each helper is called once from a fragment shader whose arguments are inputs, compiled with
`glslangValidator -V` and `spirv-opt -O`, and its instructions are counted along the longest
path through the control-flow graph (a two-regime helper costs its dearer regime, not both).
The bounds hold the gains of issue 15; before it (both regimes on every path, two erfc-based
CDFs per fract): `bl_fract` 99, `bl_step` 37, `bl_pulsetrain` 195 and its slope 102, so a
pulse of two pulse trains 390 and a pulse train's value and slope 297; now 42, 31, 86 for the
pair, 90 for value and slope fused."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from bandlimit.back.glsl.helper_library import helper_source

TOOLS = ("glslangValidator", "spirv-opt", "spirv-dis")
pytestmark = pytest.mark.skipif(any(shutil.which(t) is None for t in TOOLS),
                                reason="needs glslang-tools and spirv-tools")
_UNCOUNTED = frozenset({"OpLabel", "OpFunction", "OpFunctionEnd", "OpFunctionParameter",
                        "OpSelectionMerge", "OpLoopMerge", "OpBranch", "OpReturn", "OpVariable",
                        "OpBranchConditional", "OpSwitch", "OpUnreachable", "OpLine"})


def _blocks(disassembly: str) -> tuple[str, dict[str, tuple[int, list[str]]]]:
    """The entry block and each block's (instruction count, successors)."""
    blocks: dict[str, tuple[int, list[str]]] = {}
    entry, current, count, succ = "", "", 0, []
    for line in disassembly.splitlines():
        m = re.match(r"\s*(?:(%\w+) = )?(Op\w+)(.*)", line)
        if m is None:
            continue
        label, op, rest = m.group(1), m.group(2), m.group(3).split()
        if op == "OpLabel":
            if current:
                blocks[current] = (count, succ)
            entry = entry or label
            current, count, succ = label, 0, []
        elif op == "OpBranch":
            succ = [rest[0]]
        elif op == "OpBranchConditional":
            succ = rest[1:3]
        elif op == "OpSwitch":
            succ = [rest[1], *rest[3::2]]
        elif current and op not in _UNCOUNTED:
            count += 1
    if current:
        blocks[current] = (count, succ)
    return entry, blocks


def heaviest_path(glsl: str, tmp: Path) -> int:
    frag = tmp / "cost.frag"
    frag.write_text(glsl, encoding="utf-8")
    subprocess.run(["glslangValidator", "-V", str(frag), "-o", str(tmp / "a.spv")],
                   check=True, capture_output=True)
    subprocess.run(["spirv-opt", "-O", str(tmp / "a.spv"), "-o", str(tmp / "b.spv")], check=True)
    dis = subprocess.run(["spirv-dis", "--raw-id", str(tmp / "b.spv")], check=True,
                         capture_output=True, text=True).stdout
    entry, blocks = _blocks(dis)
    memo: dict[str, int] = {}
    for label in reversed(list(blocks)):  # structured SPIR-V: successors come later
        count, succ = blocks[label]
        memo[label] = count + max((memo.get(s, 0) for s in succ), default=0)
    return memo[entry]


def _shader(helper: str, call: str, ret: str) -> str:
    # every argument is a fragment input, so nothing folds away
    pad = ", 0.0" * (3 if ret == "float" else 4 - int(ret[-1]))
    return ("#version 450\nlayout(location = 0) in vec4 a;\nlayout(location = 0) out vec4 o;\n"
            + helper_source([helper])
            + f"void main() {{ {ret} r = {call}; o = vec4(r{pad}); }}\n")


CASES = (  # helper, call, return type, most instructions on the heaviest path
    ("bl_fract", "bl_fract(a.x, a.y)", "float", 45),
    ("bl_step", "bl_step(a.x, a.y, a.z)", "float", 34),
    ("bl_fract_vd", "bl_fract_vd(a.x, a.y)", "vec2", 55),
    ("bl_pulsetrain_vd", "bl_pulsetrain_vd(a.x, a.y, a.z)", "vec2", 95),
    ("bl_pulsetrain_pair", "bl_pulsetrain_pair(a.x, a.y, a.z, a.w)", "float", 90),
    ("bl_step_vd", "bl_step_vd(a.x, a.y, a.z)", "vec2", 35),
)


@pytest.mark.parametrize(("helper", "call", "ret", "bound"), CASES, ids=[c[0] for c in CASES])
def test_heaviest_path_of_a_helper_call(helper: str, call: str, ret: str, bound: int,
                                        tmp_path: Path) -> None:
    cost = heaviest_path(_shader(helper, call, ret), tmp_path)
    assert 10 <= cost <= bound, f"{helper}: {cost} instructions on the heaviest path"
