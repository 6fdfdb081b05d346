"""The helper loader: instantiation, dependency order, determinism, and validity in both dialects."""

from __future__ import annotations

import re

import pytest

from bandlimit.back.glsl.helper_library import (
    TYPES, UnknownHelper, dependency_order, helper_files, helper_names, helper_source, parse_helper,
)
from bandlimit.glslang import errors

HEADERS = {"glsl330": "#version 330\n", "es300": "#version 300 es\nprecision highp float;\n"}
_DEFINITION = re.compile(r"^(float|vec[234]|bool|bvec[234]) (bl_\w+)\(([^)]*)\)", re.M)


def _complete(target: str, body: str) -> str:
    return HEADERS[target] + body + "\nout vec4 bl_out;\nvoid main() { bl_out = vec4(0.0); }\n"


@pytest.mark.parametrize("target", sorted(HEADERS))
def test_every_helper_validates_in_both_dialects(target: str) -> None:
    messages = errors(_complete(target, helper_source(helper_names(), target)))
    assert not messages, "\n".join(f"{m.line}: {m.text}" for m in messages[:10])


def test_each_helper_alone_brings_its_dependencies() -> None:
    """Every helper compiles on its own, so no file leans on one it does not name."""
    for name in helper_names():
        messages = errors(_complete("es300", helper_source([name], "es300")))
        assert not messages, f"{name}: {messages[0].text}"


def test_instantiated_for_every_type_with_scalar_parameters_for_vectors() -> None:
    src = helper_source(["bl_step", "bl_floor"])
    signatures = {(m.group(1), m.group(2), m.group(3)) for m in _DEFINITION.finditer(src)}
    for ty in TYPES:
        assert (ty, "bl_floor", f"{ty} x, {ty} w") in signatures
        assert (ty, "bl_step", f"{ty} edge, {ty} x, {ty} w") in signatures
    for ty in TYPES[1:]:  # GLSL's step(float, vecN): the edge may stay a float
        assert (ty, "bl_step", f"float edge, {ty} x, {ty} w") in signatures
    assert not re.search(r"\b(T|BT|P)\b", src.replace("// ", ""))  # no placeholder left in code


def test_dependencies_come_first_and_output_is_deterministic() -> None:
    order = dependency_order(["bl_trunc", "bl_abs"])
    assert order.index("bl_erfc") < order.index("bl_normcdf") < order.index("bl_kink") < order.index("bl_abs")
    assert order.index("bl_fract") < order.index("bl_trunc")
    assert len(order) == len(set(order))
    a = helper_source(["bl_trunc", "bl_abs", "bl_trunc"])
    assert a == helper_source(["bl_abs", "bl_trunc"])
    # every function is defined before its first call
    defined: set[str] = set()
    for line in (ln.split("//")[0] for ln in a.splitlines()):
        m = _DEFINITION.match(line)
        if m:
            defined.add(m.group(2))
            continue
        for called in re.findall(r"\b(bl_\w+)\(", line):
            assert called in defined, f"{called} used before its definition"


def test_comments_only_in_the_float_instantiation() -> None:
    src = helper_source(["bl_smoothstep"])
    assert src.count("// exact: truncated moments") == 1
    assert len(re.findall(r"^\w+ bl_smoothstep\(", src, re.M)) == 7  # float; vec2-4 with P = T, float


def test_unknown_helpers_and_targets_are_refused() -> None:
    with pytest.raises(UnknownHelper, match="bl_nonesuch"):
        helper_source(["bl_nonesuch"])
    with pytest.raises(ValueError, match="glsl450"):
        helper_source(["bl_floor"], "glsl450")


def test_file_format() -> None:
    f = parse_helper("bl_demo", "// bl_demo(x): a demo.\n// requires: bl_b bl_a\nT bl_demo(T x) { return x; }\n")
    assert f.requires == ("bl_b", "bl_a") and f.generic and f.doc == ("// bl_demo(x): a demo.",)
    assert f.instantiate("vec3", "vec3", keep_comments=False).startswith("vec3 bl_demo(vec3 x)")
    for name, helper in helper_files().items():
        assert (helper.body + "".join(helper.doc)).isascii(), f"{name}: some GLSL hosts reject non-ASCII"
        assert helper.doc and helper.doc[0].startswith(f"// {name}("), f"{name}: first line names it"
        assert all(dep in helper_files() for dep in helper.requires), name
