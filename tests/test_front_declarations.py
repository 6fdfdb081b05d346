"""One declaration-list walker serves global and local declarations (`lower_stmt.declarators`).

The two copies it replaced had drifted: a local `sampler2D s;` was accepted (only the global
walker rejected samplers outside uniforms), a global `flat float g;` or `precise float g;` was
taken as a plain variable (only the local walker rejected qualifiers it does not handle), and a
redeclared uniform or output was never reported. glslang reports most of these first, so the
lowering's own checks show only without it: these tests run the lowering with glslang absent,
as on a machine without glslangValidator (the lowering then type-checks everything it accepts).
"""

from __future__ import annotations

import pytest

import bandlimit.front.glsl.validate as validate
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import parse_shader
from bandlimit.glslang import GlslangMissing
from bandlimit.ir import FLOAT, Program, dump_node

SHADE = "vec3 shade(vec2 p) {\n    %s\n    return vec3(p, %s);\n}\n"


@pytest.fixture(autouse=True)
def no_glslang(monkeypatch: pytest.MonkeyPatch) -> None:
    def missing(*args: object, **kwargs: object) -> object:
        raise GlslangMissing("glslangValidator is not installed")
    monkeypatch.setattr(validate, "validate", missing)


def at_global(decl: str, use: str = "0.0") -> str:
    return decl + "\n" + SHADE % ("", use)


def at_local(decl: str, use: str = "0.0") -> str:
    return SHADE % (decl, use)


def error(src: str) -> str:
    with pytest.raises(BandlimitError) as info:
        parse_shader(src, "t.glsl")
    return info.value.diagnostics[0].message


@pytest.mark.parametrize("decl, message", [
    ("sampler2D s;", "samplers must be uniforms"),
    ("flat float g = 1.0;", "'flat' is not allowed on a {} variable"),
    ("precise float g = 1.0;", "'precise' is not allowed on a {} variable"),
    ("const float k;", "const 'k' needs an initializer"),
    ("float a = 1.0; float a = 2.0;", "'a' is already declared in this scope"),
    ("float a[2] = float[](1.0, 2.0, 3.0);", "initializer"),
])
def test_a_bad_declaration_is_the_same_error_in_either_scope(decl: str, message: str) -> None:
    assert message.format("global") in error(at_global(decl))
    assert message.format("local") in error(at_local(decl))


@pytest.mark.parametrize("decl", ["uniform float a; uniform float a;", "uniform float a; float a = 1.0;",
                                  "float a = 1.0; uniform float a;", "out vec4 o; out vec4 o;"])
def test_a_redeclared_uniform_or_output_is_an_error(decl: str) -> None:
    assert "already declared" in error(at_global(decl))


def program(src: str) -> Program:
    return parse_shader(src, "t.glsl")


@pytest.mark.parametrize("decl, use, value", [
    ("const float a = 0.25, b = a * 2.0;", "b", 0.5),  # a later name reads an earlier one
    ("float a[] = float[](1.0, 2.0), b = a[1];", "b + a[0]", 3.0),  # an unsized array takes its size
    ("struct T { float y; } t = T(0.5);", "t.y", 0.5),  # a struct defined in the declaration
    ("highp float h = 0.75;", "h", 0.75),  # precision is no qualifier
])
def test_a_good_declaration_means_the_same_in_either_scope(decl: str, use: str, value: float) -> None:
    g, loc = program(at_global(decl, use)), program(at_local(decl, use))
    assert g.result is loc.result  # hash-consed: the same value, node for node
    assert f"const {value!r} : float" in dump_node(g.result)


def test_uniforms_and_outputs_are_declared_globally_only() -> None:
    prog = program("uniform float u;\n" + SHADE % ("", "u"))
    assert [(x.name, x.type, x.declared) for x in prog.uniforms] == [("u", FLOAT, True)]
    assert "'uniform' is not allowed on a local variable" in error(at_local("uniform float u;", "u"))
    assert "'out' is not allowed on a local variable" in error(at_local("out vec4 o;"))
