"""Bad inputs give a rendered diagnostic (file:line:col, source line, caret, hint) — snapshot
tested against tests/front/bad/NAME.expected — and, through the CLI, exit code 2 with the
message on stderr, no traceback and no output file.

Regenerate the snapshots with
`BANDLIMIT_BLESS=1 .venv/bin/python -m pytest tests/test_front_diagnostics.py`.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from bandlimit.cli import main
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import MAX_SOURCE_BYTES, load_shader, parse_shader

FRONT = Path(__file__).resolve().parent / "front"
BAD = sorted((FRONT / "bad").glob("*.glsl"))
BLESS = os.environ.get("BANDLIMIT_BLESS") == "1"


def _rendered(path: Path) -> str:
    """The diagnostics for `path`, with the path relative to tests/front (stable snapshots)."""
    cwd = os.getcwd()
    os.chdir(FRONT)
    try:
        with pytest.raises(BandlimitError) as info:
            load_shader(path.relative_to(FRONT))
    finally:
        os.chdir(cwd)
    return "\n".join(d.render() for d in info.value.diagnostics) + "\n"


def test_corpus_is_large() -> None:
    assert len(BAD) >= 30


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_input_snapshot(path: Path) -> None:
    got = _rendered(path)
    expected = path.with_suffix(".expected")
    if BLESS:
        expected.write_text(got)
    assert expected.exists(), f"no snapshot {expected.name}; run with BANDLIMIT_BLESS=1"
    assert got == expected.read_text()
    first = got.splitlines()[0]
    assert first.startswith(f"bad/{path.name}") and ": error: " in first
    assert "= hint: " in got


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_cli_check_fails_cleanly(path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "emitted.glsl"
    code = main(["check", str(path), "--emit", str(out)])
    captured = capsys.readouterr()
    assert code == 2
    assert "Traceback" not in captured.err and "Traceback" not in captured.out
    message = path.with_suffix(".expected").read_text().splitlines()[0].split(": error: ", 1)[1]
    assert " ".join(message.split()) in " ".join(captured.err.split())
    assert not out.exists()


def test_huge_file(tmp_path: Path) -> None:
    big = tmp_path / "huge.glsl"
    line = "float f(float x) { return x * 2.0; } // padding padding padding padding\n"
    with big.open("w") as fh:
        for _ in range(50 * 2**20 // len(line) + 1):
            fh.write(line)
    assert big.stat().st_size >= 50 * 2**20
    with pytest.raises(BandlimitError) as info:
        load_shader(big)
    text = info.value.diagnostics[0].render()
    assert "too large (50.0 MiB)" in text and f"up to {MAX_SOURCE_BYTES // 2**20} MiB" in text
    assert main(["check", str(big)]) == 2


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(BandlimitError) as info:
        load_shader(tmp_path / "nope.glsl")
    assert "no such file" in info.value.diagnostics[0].render()


def test_entry_option_names_a_missing_function() -> None:
    with pytest.raises(BandlimitError) as info:
        parse_shader("vec3 shade(vec2 p) { return vec3(p, 0.0); }", "x.glsl", entry="pattern")
    text = info.value.diagnostics[0].render()
    assert text.startswith("x.glsl:1:6: error: no function named 'pattern'")
    assert "defined functions: shade" in text


def test_entry_option_picks_a_function() -> None:
    src = "vec3 a(vec2 p) { return vec3(p, 0.0); }\nfloat b(vec2 q) { return q.y; }\n"
    prog = parse_shader(src, "x.glsl", entry="b")
    assert (prog.entry.kind, prog.entry.name, prog.entry.param) == ("shade", "b", "q")
    with pytest.raises(BandlimitError):
        parse_shader(src, "x.glsl")  # neither is called shade


def test_mutated_shaders_never_crash() -> None:
    """Truncated, spliced and cut corpus shaders give diagnostics (or lower), never a crash."""
    import random

    files = sorted((FRONT.parent / "corpus" / "valid").glob("*.glsl")) + sorted((FRONT / "valid").glob("*.glsl"))
    rng = random.Random(7)
    tokens = ["+", "(", ")", "{", "}", ";", ",", ".x", "[0]", "1.0", "return", "for", "float", "=", "++",
              "?", "break", "discard", "#define X\n", "\n#if 1\n", "struct", "uniform"]
    diagnosed = 0
    for _ in range(40):
        src = rng.choice(files).read_text()
        i = rng.randrange(len(src))
        kind = rng.randrange(3)
        if kind == 0:
            src = src[:i]
        elif kind == 1:
            src = src[:i] + rng.choice(tokens) + src[i:]
        else:
            src = src[:i] + src[i + rng.randrange(1, 20):]
        try:
            parse_shader(src, "m.glsl")
        except BandlimitError as exc:
            diagnosed += 1
            assert all(d.render().startswith("m.glsl") for d in exc.diagnostics)
    assert diagnosed >= 20
