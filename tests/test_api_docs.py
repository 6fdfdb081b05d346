"""docs/api.md runs: its Python code blocks execute in order, in one namespace, and their
assertions hold. The block that translates to other languages skips when the translators are
missing (tests/test_targets.py says which); every other block needs only the renderer."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from bandlimit.back.targets import TRANSLATED, missing_tools

DOC = Path(__file__).resolve().parents[1] / "docs" / "api.md"
BLOCK = re.compile(r"^```python\n(.*?)^```$", re.MULTILINE | re.DOTALL)


def blocks() -> list[str]:
    return BLOCK.findall(DOC.read_text(encoding="utf-8"))


def test_the_doc_has_examples_of_each_call() -> None:
    text = "\n".join(blocks())
    for call in ("compile_shader(", "compile_program(", "verified_compile(", "tune(",
                 "evaluate(", "translations("):
        assert call in text, call


@pytest.mark.slow
def test_api_examples_run() -> None:
    missing = sorted({t for target in TRANSLATED for t in missing_tools(target)})
    namespace: dict[str, object] = {"__name__": "api_md"}
    ran = 0
    for n, code in enumerate(blocks()):
        if "translations(" in code and missing:
            continue  # needs the translators; the other blocks still run
        exec(compile(code, f"{DOC.name} block {n + 1}", "exec"), namespace)
        ran += 1
    assert ran >= len(blocks()) - 1
