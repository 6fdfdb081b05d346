"""Issue 17, the front end's part: every failure of the adversarial pass that the front end owns,
kept as a regression test (items 2, 9, 11 and 12).

Each bad input must end in exit code 2 with one rendered diagnostic (file:line:col, the source
line, a caret) and no traceback; each good one must check and compile. The shaders are small
ones of our own that reproduce what the Book of Shaders examples and the scripted pass hit.
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import numpy as np
import pytest

from bandlimit.cli import main
from bandlimit.compiler import compile_program, compile_shader
from bandlimit.front.glsl import parse_shader
from bandlimit.front.glsl.macros import MAX_EXPANSION, MAX_MACRO_DEPTH
from bandlimit.front.glsl.ppexpr import PPExprError
from bandlimit.front.glsl.ppexpr import evaluate as pp_evaluate
from bandlimit.front.glsl.typenames import MAX_NESTING
from bandlimit.glslang import errors
from bandlimit.summary import summarize
from front.ir_eval import evaluate


def _shade(body: str, result: str) -> str:
    return f"vec3 shade(vec2 p) {{\n{body}    return {result};\n}}\n"


def _run(tmp_path: Path, name: str, text: str, *args: str,
         capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    path = tmp_path / name
    path.write_text(text)
    code = main([args[0], str(path), *args[1:]])
    out, err = capsys.readouterr()
    return code, out, err


def _one_diagnostic(err: str, name: str) -> tuple[int, int, str]:
    """(line, column, message) of the single diagnostic in `err`; no traceback."""
    assert "Traceback" not in err
    heads = re.findall(rf"{re.escape(name)}:(\d+):(\d+): error: (.*)", err)
    assert len(heads) == 1, err
    line, col, message = heads[0]
    return int(line), int(col), message


def _validates(glsl: str) -> bool:
    """The compiled `shade_bl` file, called from a main(), is valid GLSL 330."""
    body = "\n".join(line for line in glsl.splitlines() if not line.startswith("#version"))
    main_fn = ("out vec4 o;\nvoid main() {\n    vec2 p = gl_FragCoord.xy * 0.01;\n"
               "    o = vec4(shade_bl(p, vec2(0.01, 0.0), vec2(0.0, 0.01)), 1.0);\n}\n")
    return errors(f"#version 330\n{body}\n{main_fn}") == []


# -- item 2: big expressions ----------------------------------------------------------------

def _long_sum(n: int) -> str:
    return " + ".join(f"p.x*{i}.0" for i in range(n))


def test_a_600_term_sum_checks(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(tmp_path, "sum.glsl", _shade(f"    float s = {_long_sum(600)};\n",
                                                       "vec3(s)"), "check", capsys=capsys)
    assert code == 0, err
    assert "IR nodes      1802" in out  # 600 constants, 600 products, 599 sums, p, p.x, vec3


def test_a_5000_term_sum_checks_and_compiles(tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    """A left-deep chain 5000 long through every pass: lowering, the analyses (the variance
    model's polynomial and variance memos recursed once per term), the rewrite, emission."""
    text = _shade(f"    float s = {_long_sum(5000)};\n", "vec3(fract(s))")
    code, out, err = _run(tmp_path, "sum.glsl", text, "check", capsys=capsys)
    assert code == 0, err
    assert "candidate sites 1" in out
    code, out, err = _run(tmp_path, "sum.glsl", text, "compile", "--no-verify", "-o",
                          str(tmp_path / "out.glsl"), capsys=capsys)
    assert code == 0, err
    assert "1 candidate sites, 1 replaced" in out
    glsl = (tmp_path / "out.glsl").read_text()
    assert "p.x * 4999.0" in glsl and "bl_fract(" in glsl
    assert _validates(glsl)


def test_a_5000_statement_sum_compiles() -> None:
    lines = "".join(f"    s = s + p.y*{i}.0;\n" for i in range(5000))
    result = compile_shader(_shade(f"    float s = 0.0;\n{lines}", "vec3(step(fract(s), 0.5))"),
                            "acc.glsl")
    assert [s.rule for s in result.sites] == ["fract", "step"]  # a pulse train: exact
    assert result.exact
    assert _validates(result.glsl)


def test_900_parentheses_and_2000_nested_calls_check() -> None:
    parens = parse_shader(_shade("    float s = " + "(" * 900 + "p.x" + ")" * 900 + ";\n",
                                 "vec3(s)"))
    assert parens.result.args[0].op == "swizzle"  # vec3(p.x): the parentheses are gone
    calls = parse_shader(_shade("    float s = " + "sin(" * 2000 + "p.x" + ")" * 2000 + ";\n",
                                "vec3(s)"))
    assert summarize(calls).candidate_sites == 2000
    # fract(fract(u)) is fract(u): the normalisation folds a plain nest to one site
    tiles = parse_shader(_shade("    float s = " + "fract(" * 2000 + "p.x" + ")" * 2000 + ";\n",
                                "vec3(s)"))
    assert summarize(tiles).candidate_sites == 1


def test_pathological_nesting_is_a_diagnostic_at_the_node(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    n = MAX_NESTING + 500
    text = _shade("    float s = " + "fract(" * n + "p.x" + ")" * n + ";\n", "vec3(s)")
    code, _, err = _run(tmp_path, "deep.glsl", text, "check", capsys=capsys)
    assert code == 2
    line, col, message = _one_diagnostic(err, "deep.glsl")
    assert line == 2 and col > 4 * MAX_NESTING  # inside the nest, not at the file
    assert f"nests too deeply here (limit {MAX_NESTING} levels" in message


def test_a_1000_term_conditional_chain_is_lowered_once() -> None:
    """`c0 ? a : c1 ? b : ...` asked, at every `?:`, whether the rest of the chain has side
    effects, walking it again each time (24 s for 1000 terms); effect-free ranges are kept."""
    chain = "".join(f"p.x < {i}.0 ? {i}.0 : " for i in range(1000))
    start = time.perf_counter()
    program = parse_shader(_shade(f"    float s = {chain}-1.0;\n", "vec3(s)"))
    assert time.perf_counter() - start < 20.0  # quadratic took 24 s alone, linear ~1 s
    got = evaluate(program.result, {"p": np.array([2.5, 0.0], np.float32)})
    assert got[0] == pytest.approx(3.0)  # the first i with 2.5 < i


# -- item 2: `#if` expressions ----------------------------------------------------------------

@pytest.mark.parametrize(("text", "value"), [
    ("1 + 2 * 3", 7), ("(1 + 2) * 3", 9), ("1 - 2 - 3", -4), ("-3 / 2", -1), ("-3 % 2", -1),
    ("1 ? 0 ? 5 : 6 : 7", 6), ("0 ? 1 : 0 ? 2 : 3", 3), ("(1 ? 2 : 3) + 1", 3),
    ("1 << 2 + 1", 8), ("1 || 0 && 0", 1), ("3 > 2 > 1", 0), ("0x10 + 010", 24),
    ("1 << 62 << 1", -(1 << 63)),  # 64-bit arithmetic, not Python's unbounded ints
    ("!" * 50_000 + "1", 1), ("(" * 1000 + "1" + ")" * 1000, 1), ("-" * 3 + "1", -1),
])
def test_if_expressions_evaluate_without_recursion(text: str, value: int) -> None:
    assert pp_evaluate(text) == value


@pytest.mark.parametrize(("text", "message"), [
    ("1 +", "unexpected end of expression"), ("(1", "expected ')'"), ("1)", "unexpected ')'"),
    ("1 ? 2", "expected ':'"), ("(1 ? 2)", "expected ':'"), ("1 : 2", "unexpected ':'"),
    ("1 2", "unexpected 2"), ("1 / 0", "division by zero"), ("1 << 64", "shift by 64"),
    ("09", "bad integer literal"), ("1" * 5000, "too long"),
])
def test_bad_if_expressions_are_errors(text: str, message: str) -> None:
    with pytest.raises(PPExprError, match=re.escape(message)):
        pp_evaluate(text)


def test_an_if_with_1000_parentheses_checks(tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    text = "#if " + "(" * 1000 + "0" + ")" * 1000 + "\nbroken\n#endif\n" + \
        _shade("", "vec3(p.x)")
    code, _, err = _run(tmp_path, "if.glsl", text, "check", capsys=capsys)
    assert code == 0, err  # the false branch is dropped, so `broken` never parses


def test_an_if_with_50000_nots_ends_in_a_diagnostic(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    """Our preprocessor evaluates it; glslangValidator (which sees the source) may crash on it,
    which must read as a diagnostic, not as an empty message or a traceback."""
    text = "#if " + "!" * 50_000 + "1\n#endif\n" + _shade("", "vec3(p.x)")
    code, _, err = _run(tmp_path, "not.glsl", text, "check", capsys=capsys)
    assert code in (0, 2) and "Traceback" not in err
    if code == 2:
        _, _, message = _one_diagnostic(err, "not.glsl")
        assert message.strip()


# -- item 9: the macro bomb -------------------------------------------------------------------

def _bomb(levels: int) -> str:
    defines = ["#define A0 p.x"] + [f"#define A{i} (A{i - 1}+A{i - 1})"
                                    for i in range(1, levels + 1)]
    return "\n".join(defines) + "\n" + _shade("", f"vec3(fract(A{levels}))")


def test_the_macro_bomb_is_a_quick_diagnostic(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    start = time.perf_counter()
    code, _, err = _run(tmp_path, "bomb.glsl", _bomb(39), "check", capsys=capsys)
    assert time.perf_counter() - start < 10.0  # it ran past 90 s (and 640 MB at 18 levels)
    assert code == 2
    line, col, message = _one_diagnostic(err, "bomb.glsl")
    assert (line, col) == (42, 23)  # the use of A39 in `return vec3(fract(A39));`
    assert f"macro expansion is too large (over {MAX_EXPANSION} characters)" in message


def test_a_moderate_macro_tree_still_expands() -> None:
    program = parse_shader(_bomb(10))
    got = evaluate(program.result, {"p": np.array([0.3, 0.0], np.float32)})
    assert got[0] == pytest.approx((1024 * 0.3) % 1.0, abs=1e-3)


def test_function_like_macro_bombs_in_if_are_diagnostics(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    nest = "F(" * 24 + "1" + ")" * 24
    text = f"#define F(x) (x+x)\n#if {nest}\n#endif\n" + _shade("", "vec3(p.x)")
    code, _, err = _run(tmp_path, "fbomb.glsl", text, "check", capsys=capsys)
    assert code == 2
    line, _, message = _one_diagnostic(err, "fbomb.glsl")
    assert line == 2 and "macro expansion is too large" in message


def test_macro_chains_nest_to_a_limit(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    n = MAX_MACRO_DEPTH + 50
    defines = ["#define M0 p.x"] + [f"#define M{i} M{i - 1}" for i in range(1, n + 1)]
    text = "\n".join(defines) + "\n" + _shade("", f"vec3(M{n})")
    code, _, err = _run(tmp_path, "chain.glsl", text, "check", capsys=capsys)
    assert code == 2
    _, _, message = _one_diagnostic(err, "chain.glsl")
    assert f"nest more than {MAX_MACRO_DEPTH} deep" in message
    short = "\n".join(defines[:100]) + "\n" + _shade("", "vec3(M99)")
    assert parse_shader(short).result.type.n == 3


# -- item 11: clearer messages ----------------------------------------------------------------

def test_an_unknown_version_points_at_its_number(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = _run(tmp_path, "v.glsl", "#version 999\n" + _shade("", "vec3(p.x)"), "check",
                        capsys=capsys)
    assert code == 2
    assert _one_diagnostic(err, "v.glsl") == (1, 10, "unsupported GLSL version '999'")
    assert "/tmp" not in err.replace(str(tmp_path), "") and "bandlimit-glslang" not in err


@pytest.mark.parametrize("version", ["330", "330 core", "300 es", "100", "450"])
def test_known_versions_pass(version: str) -> None:
    assert parse_shader(f"#version {version}\n" + _shade("", "vec3(p.x)")).version == version


def test_a_missing_operand_points_at_the_parenthesis(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    text = _shade("    float a = fract(p.x * );\n", "vec3(a)")
    code, _, err = _run(tmp_path, "op.glsl", text, "check", capsys=capsys)
    assert code == 2
    line, col, message = _one_diagnostic(err, "op.glsl")
    assert (line, col) == (2, 27)  # the `)`, not the statement's first column
    assert message == "syntax error: expected an expression after '*', found ')'"


def test_a_negative_index_points_at_its_subscript(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    text = _shade("    float a[3] = float[3](1.0, 2.0, 3.0);\n    int i = 1;\n"
                  "    float b = a[i] + a[-1];\n", "vec3(b)")
    code, _, err = _run(tmp_path, "idx.glsl", text, "check", capsys=capsys)
    assert code == 2
    line, col, message = _one_diagnostic(err, "idx.glsl")
    assert (line, col) == (4, 23) and "out of range '-1'" in message  # a[-1], not a[i]


def test_arrays_of_arrays_say_what_is_unsupported(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = _run(tmp_path, "aoa.glsl", _shade("    float a[2][2];\n", "vec3(p.x)"),
                        "check", capsys=capsys)
    assert code == 2
    line, col, message = _one_diagnostic(err, "aoa.glsl")
    assert (line, col) == (2, 15)  # the second dimension
    assert message == "arrays of arrays are not supported in GLSL 330"
    assert "one-dimensional array" in err  # the hint says what to write instead


# -- item 12: what the Book of Shaders examples hit -------------------------------------------

OVERLOADS = """float f(float x) { return fract(x); }
float f(vec2 v) { return f(v.x) + f(v.y); }
vec3 shade(vec2 p) {
    return vec3(f(p));
}
"""


def test_overloads_call_each_other() -> None:
    program = parse_shader(OVERLOADS, "over.glsl")
    got = evaluate(program.result, {"p": np.array([1.25, 2.5], np.float32)})
    assert got[0] == pytest.approx(0.75)
    assert summarize(program).candidate_sites == 2


def test_real_recursion_is_still_rejected() -> None:
    text = "float f(float x) { return f(x); }\n" + _shade("", "vec3(f(p.x))")
    with pytest.raises(Exception, match=r"recursive call of 'f' \(f -> f\)"):
        parse_shader(text)


@pytest.mark.parametrize("body", [
    "    vec2 s = vec2(sin(u_time) + 1.0);\n    float a = fract(p.x * s.y);\n",
    "    vec3 c = vec3(p.x);\n    c.rb += 0.5;\n    float a = fract(c.b + c.g);\n",
])
def test_swizzles_of_broadcast_constructors_compile(body: str) -> None:
    text = "uniform float u_time;\n" + _shade(body, "vec3(a)")
    result = compile_shader(text, "bcast.glsl")
    assert [s.rule for s in result.sites] == ["fract"]
    assert _validates(result.glsl)


SITES = """uniform float u_time;
float shape(vec2 p, float r) {
    return smoothstep(r, r + 0.01, length(p - 0.5));
}
vec3 shade(vec2 p) {
    float a = abs(fract(p.x * 3.0) - 0.5);
    float b = step(0.5, fract(p.y * 2.0 + u_time));
    float c = p.x > 0.5 ? shape(p, 0.2) : floor(p.y * 4.0) / 4.0;
    return vec3(a * b, c, sin(p.x * 10.0));
}
"""


def test_check_counts_the_sites_compile_considers() -> None:
    """`check` counted the paper's Table 1 sites only (BoS 07/batman: 0 against compile's 4);
    it now counts from the compiler's own analyses."""
    program = parse_shader(SITES, "sites.glsl")
    compiled = compile_program(program)
    assert summarize(program).candidate_sites == len(compiled.sites)
    assert {s.kind for s in compiled.sites} >= {"call", "select"}
