"""Issue 17, the CLI and file I/O part: each failure of the adversarial pass, kept as a test.

Every command here exits 0 with a correct result or 2 with a diagnostic; none prints a
traceback, hangs, or changes a file it was not asked to write. Special files (FIFOs, device
nodes) are made under tmp_path only; the real /dev/full and devices are never an output.
"""

from __future__ import annotations

import errno
import json
import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image

from bandlimit import files
from bandlimit.cli import main
from bandlimit.shaders import builtin_path

ROOT = Path(__file__).resolve().parents[1]
CHECKER2 = builtin_path("checker2")
TEXTURED = "uniform sampler2D tex0;\nvec3 shade(vec2 p) { return texture(tex0, p).rgb; }\n"
SMALL_EVAL = ["--res", "8", "--gt-spp", "8", "--frames", "1"]


def run_cli(*args: str, stdin: bytes | None = None, cwd: Path | None = None,
            env: dict[str, str] | None = None) -> subprocess.CompletedProcess[bytes]:
    environ = {**os.environ, "PYTHONPATH": str(ROOT / "src"), **(env or {})}
    return subprocess.run([sys.executable, "-m", "bandlimit.cli", *args], input=stdin,
                          capture_output=True, timeout=120, cwd=cwd, env=environ)


def clean(err: str) -> bool:
    """No traceback and no internal file path in what the user sees."""
    return "Traceback" not in err and "Warning" not in err and "site-packages" not in err \
        and "/bandlimit/" not in err


@pytest.fixture(autouse=True)
def _own_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "cache"))


@pytest.fixture(scope="module")
def result_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("results") / "checker2"
    cache = tmp_path_factory.mktemp("cache")
    done = run_cli("eval", "checker2", *SMALL_EVAL, "--results", str(out),
                   env={"BANDLIMIT_CACHE": str(cache)})
    assert done.returncode == 0, done.stderr.decode()
    return out


def snapshot(directory: Path) -> dict[str, bytes]:
    return {str(p.relative_to(directory)): p.read_bytes() for p in sorted(directory.rglob("*"))
            if p.is_file()}


# -- item 1: rich markup and emoji codes in user text ---------------------------------------

@pytest.mark.parametrize("name", ["[", "[red]c", ":x:", "[bold]"])
def test_check_and_compile_print_paths_as_they_are(name: str, tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    directory = tmp_path / f"{name}["
    directory.mkdir()
    shader = directory / "bad].glsl"  # the path reads `{name}[/bad].glsl`
    shutil.copy(CHECKER2, shader)
    assert main(["check", str(shader)]) == 0
    assert f"{shader}: ok" in capsys.readouterr().out
    out = directory / "x].glsl"
    assert main(["compile", str(shader), "-o", str(out), "--no-verify"]) == 0
    assert out.exists() and f"wrote {out}\n" in capsys.readouterr().out


def test_an_emoji_code_in_source_keeps_the_caret_column(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / ":x:.glsl"
    shader.write_text("vec3 shade(vec2 p) { return vec3(:x:); }\n")
    assert main(["check", str(shader)]) == 2
    err = capsys.readouterr().err
    assert f"{shader}:1:" in err and "❌" not in err
    source, caret = [line for line in err.splitlines() if "|" in line or line.strip() == "^"][:2]
    assert source.index(":x:") == caret.index("^")


def test_render_view_eval_and_report_print_paths_as_they_are(
        result_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "[").mkdir()
    shader = tmp_path / "[" / "x][red]:x:.glsl"
    shutil.copy(CHECKER2, shader)
    png, page, html = (tmp_path / "[" / f"x][red]{n}" for n in ("r.png", "v.html", "rep.html"))
    assert main(["render", str(shader), "--res", "8", "-o", str(png)]) == 0
    assert main(["view", str(shader), "-o", str(page)]) == 0
    assert main(["report", str(result_dir), "-o", str(html)]) == 0
    out = capsys.readouterr().out
    assert f"wrote {png} (8x8" in out and f"wrote {page}" in out and f"wrote {html}" in out
    assert main(["eval", str(shader), *SMALL_EVAL]) == 0
    assert "x][red]:x:.glsl" in capsys.readouterr().out


def test_tune_prints_paths_as_they_are(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "[/t].glsl"
    assert main(["tune", "checker2", "-o", str(out), "--res", "8", "--gt-spp", "8",
                 "--population", "2", "--generations", "1", "--restarts", "0",
                 "--simplex-restarts", "0"]) == 0
    assert f"wrote {out} and {out.with_suffix('.tune.json')}" in capsys.readouterr().out


# -- items 3 and 4: every numeric option finite and in range ---------------------------------

BAD_OPTIONS = [
    ("compile", "--sigma", ["nan", "inf", "-inf", "0", "-1", "1e300", "1e-300", "x"]),
    ("render", "--sigma", ["nan", "inf", "0"]),
    ("render", "--res", ["100000", "0", "-5", "nan", "1.5"]),
    ("render", "--spp", ["0", "1e9", "99999999"]),
    ("render", "--seed", ["-1", "nan", str(2**64)]),
    ("eval", "--res", ["100000"]),
    ("eval", "--gt-spp", ["0", "100000000"]),
    ("eval", "--frames", ["0", "nan"]),
    ("tune", "--budget", ["0", "-1", "nan", "inf"]),
    ("tune", "--seed", ["-1"]),
    ("tune", "--population", ["0", "1e12"]),
    ("view", "--res", ["100000"]),
]


@pytest.mark.parametrize("command, flag, values", BAD_OPTIONS)
def test_meaningless_numbers_are_refused(command: str, flag: str, values: list[str], tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "o.out"
    args = [command, "checker2"] + ([] if command == "eval" else ["-o", str(out)])
    for value in values:
        with pytest.raises(SystemExit) as stop:
            main([*args, f"{flag}={value}"])
        assert stop.value.code == 2
        err = capsys.readouterr().err
        assert f"argument {flag}: expected" in err and "finite" in err and clean(err)
    assert not out.exists()


def test_bench_tune_seconds_are_checked(capsys: pytest.CaptureFixture[str]) -> None:
    for value in ("nan", "-1", "inf"):
        with pytest.raises(SystemExit):
            main(["bench", "--tune-s", value])
    assert "argument --tune-s" in capsys.readouterr().err


@pytest.mark.parametrize("value", ["nan", "inf", "1e39", "1,nan", str(2**40)])
def test_uniform_values_are_finite_and_fit(value: str, tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "u.glsl"
    shader.write_text("uniform float uf;\nvec3 shade(vec2 p) { return vec3(uf * p.x); }\n")
    assert main(["render", str(shader), "--res", "8", "-o", str(tmp_path / "u.png"),
                 "--uniform", f"uf={value}"]) == 2
    err = capsys.readouterr().err
    assert "--uniform value" in err and clean(err) and not (tmp_path / "u.png").exists()


def test_the_defaults_and_the_limits_still_pass(tmp_path: Path) -> None:
    out = tmp_path / "s.glsl"
    assert main(["compile", "checker2", "-o", str(out), "--no-verify", "--sigma", "64"]) == 0
    assert "sigma=64" in out.read_text()
    assert main(["render", "checker2", "--res", "8", "--spp", "4", "--seed", str(2**64 - 1),
                 "-o", str(tmp_path / "r.png")]) == 0


def _png(path: Path, size: tuple[int, int]) -> Path:
    Image.new("L", size).save(path)
    return path


def test_huge_textures_are_refused_before_decoding(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    shader = tmp_path / "t.glsl"
    shader.write_text(TEXTURED)
    out = tmp_path / "t.png"
    bomb = _png(tmp_path / "bomb.png", (20000, 20000))  # a decompression bomb for PIL
    wide = _png(tmp_path / "wide.png", (5000, 2))
    for image in (bomb, wide):
        assert main(["render", str(shader), "--res", "8", "-o", str(out),
                     "--texture", f"tex0={image}"]) == 2
        err = capsys.readouterr().err
        assert f"{image}: error:" in err and clean(err)
    assert "textures up to 4096x4096" in err and not out.exists()
    small = _png(tmp_path / "small.png", (4, 4))
    assert main(["render", str(shader), "--res", "8", "-o", str(out),
                 "--texture", f"tex0={small}"]) == 0


# -- items 5 and 6: report never writes into, nor reads outside, its result directory --------

@pytest.mark.parametrize("target", ["results.json", "images/1spp_view0.png", "../checker2/x.html",
                                    "original.glsl"])
def test_report_refuses_outputs_inside_its_inputs(target: str, result_dir: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    before = snapshot(result_dir)
    assert main(["report", str(result_dir), "-o", str(result_dir / target)]) == 2
    err = capsys.readouterr().err
    assert "which this command reads; refusing" in err and clean(err)
    assert snapshot(result_dir) == before


def _copy(result_dir: Path, tmp_path: Path) -> Path:
    copy = tmp_path / "copy"
    shutil.copytree(result_dir, copy)
    return copy


@pytest.mark.parametrize("name", ["images/1spp_view0.png", "original.glsl", "results.json"])
def test_report_never_follows_a_link_out_of_the_directory(
        name: str, result_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    copy = _copy(result_dir, tmp_path)
    secret = tmp_path / "secret.png"
    secret.write_bytes((copy / name).read_bytes())  # even a valid file, when it lies outside
    (copy / name).unlink()
    (copy / name).symlink_to(secret)
    out = tmp_path / "r.html"
    assert main(["report", str(copy), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "points outside the result directory" in err and clean(err) and not out.exists()


def test_report_embeds_only_png_files(result_dir: Path, tmp_path: Path,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    copy = _copy(result_dir, tmp_path)
    image = copy / "images" / "1spp_view0.png"
    image.write_text("root:x:0:0:root:/root:/bin/bash\n")
    out = tmp_path / "r.html"
    assert main(["report", str(copy), "-o", str(out)]) == 2
    assert "not a PNG image" in capsys.readouterr().err and not out.exists()
    image.unlink()
    os.mkfifo(image)  # not a regular file: refused without opening it (no hang)
    assert main(["report", str(copy), "-o", str(out)]) == 2
    assert "not a regular file" in capsys.readouterr().err and not out.exists()
    image.unlink()
    (copy / "images" / "1spp_view0.png").symlink_to(copy / "images" / "16spp_view0.png")
    assert main(["report", str(copy), "-o", str(out)]) == 0  # a link inside is fine


# -- item 7: only regular writable files (or new paths) are replaced; `-o -` is stdout -------

def test_a_fifo_or_read_only_output_is_refused(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    fifo = tmp_path / "fifo.glsl"
    os.mkfifo(fifo)
    readonly = tmp_path / "ro.glsl"
    readonly.write_text("keep")
    readonly.chmod(0o444)
    link = tmp_path / "link.glsl"
    link.symlink_to(fifo)
    for out, why in ((fifo, "not a regular file"), (link, "not a regular file"),
                     (readonly, "read-only")):
        assert main(["compile", "checker2", "-o", str(out), "--no-verify"]) == 2
        err = capsys.readouterr().err
        assert f"{out}: error:" in err and why in err and clean(err)
    assert stat.S_ISFIFO(fifo.stat().st_mode) and readonly.read_text() == "keep"
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() != 0,
                    reason="making a device node needs root")
def test_a_device_node_output_is_refused(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    node = tmp_path / "null"  # a private /dev/null (1, 3) under tmp_path, never a real device
    os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    for command in (["compile", "checker2", "--no-verify", "-o"],
                    ["render", "checker2", "--res", "8", "-o"]):
        assert main([*command, str(node)]) == 2
        assert "not a regular file" in capsys.readouterr().err
    assert stat.S_ISCHR(node.stat().st_mode)


def test_dash_means_standard_output(tmp_path: Path) -> None:
    done = run_cli("compile", "checker2", "-o", "-", "--no-verify", cwd=tmp_path)
    assert done.returncode == 0
    assert done.stdout.startswith(b"// Band-limited by bandlimit")
    assert b"candidate sites" not in done.stdout
    assert b"6 candidate sites" in done.stderr
    done = run_cli("render", "checker2", "--res", "8", "-o", "-", cwd=tmp_path)
    assert done.returncode == 0 and done.stdout.startswith(b"\x89PNG\r\n\x1a\n")
    assert [p.name for p in tmp_path.iterdir() if p.name != "cache"] == []


def test_an_output_ending_in_a_slash_is_refused(tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["compile", "checker2", "-o", str(tmp_path / "dir") + "/", "--no-verify"]) == 2
    assert "ends with '/'" in capsys.readouterr().err
    (tmp_path / "d").mkdir()
    assert main(["compile", "checker2", "-o", str(tmp_path / "d") + "/", "--no-verify"]) == 2
    assert "is a directory" in capsys.readouterr().err
    assert not (tmp_path / "dir").exists() and list((tmp_path / "d").iterdir()) == []


# -- item 9: FIFOs and pipes as inputs: no hang, the size cap applies ------------------------

def test_a_fifo_as_shader_or_texture_gives_up(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(files, "READ_TIMEOUT_S", 0.3)
    fifo = tmp_path / "f.glsl"
    os.mkfifo(fifo)
    assert main(["check", str(fifo)]) == 2
    assert "no data for 0.3 s" in capsys.readouterr().err
    shader = tmp_path / "t.glsl"
    shader.write_text(TEXTURED)
    assert main(["render", str(shader), "--res", "8", "-o", str(tmp_path / "t.png"),
                 "--texture", f"tex0={fifo}"]) == 2
    err = capsys.readouterr().err
    assert f"{fifo}: error: cannot read the image" in err and clean(err)


def test_stdin_is_read_with_the_size_cap(tmp_path: Path) -> None:
    done = run_cli("check", "/dev/stdin", stdin=CHECKER2.read_bytes())
    assert done.returncode == 0 and b"/dev/stdin: ok" in done.stdout
    done = run_cli("check", "/dev/stdin", stdin=b"// x\n" * (300 << 10))  # 1.5 MiB through a pipe
    assert done.returncode == 2 and b"too large (more than 1 MiB)" in done.stderr
    done = run_cli("render", "/dev/stdin", "--res", "8", "-o", str(tmp_path / "s.png"),
                   stdin=CHECKER2.read_bytes())  # read once, though render looks at it twice
    assert done.returncode == 0, done.stderr


def test_read_bounded_stops_one_byte_past_the_limit() -> None:
    assert len(files.read_bounded("/dev/zero", 1000)) == 1001
    assert files.read_bounded(CHECKER2, 1 << 20) == CHECKER2.read_bytes()
    with pytest.raises(IsADirectoryError):
        files.read_bounded(CHECKER2.parent, 10)


# -- item 10: an unusable cache is warned about once -------------------------------------------

def test_an_unwritable_cache_is_warned_about_once(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    done = run_cli("eval", "checker2", *SMALL_EVAL, "--json",
                   env={"BANDLIMIT_CACHE": str(blocker / "cache")})
    assert done.returncode == 0, done.stderr
    err = done.stderr.decode()
    assert err.count("warning: the ground-truth cache") == 1 and "going on without it" in err
    assert json.loads(done.stdout)["shader"] == "checker2"


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only directories")
def test_a_read_only_cache_directory_is_warned_about(tmp_path: Path) -> None:
    cache = tmp_path / "ro"
    cache.mkdir(mode=0o500)
    done = run_cli("eval", "checker2", *SMALL_EVAL, env={"BANDLIMIT_CACHE": str(cache)})
    assert done.returncode == 0 and done.stderr.decode().count("going on without it") == 1


# -- item 11: clear messages ---------------------------------------------------------------

def test_a_full_disk_names_the_output(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    def full(fd: int) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(files.os, "fsync", full)
    out = tmp_path / "o.glsl"
    assert main(["compile", "checker2", "-o", str(out), "--no-verify"]) == 2
    err = capsys.readouterr().err
    assert f"{out}: error: cannot write the output: No space left on device" in err
    assert "<input>" not in err and "Errno" not in err and not out.exists()
    assert [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_an_unwritable_directory_names_the_output_not_the_temporary(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "o.glsl"

    def denied(**kwargs: object) -> tuple[int, str]:
        raise PermissionError(errno.EACCES, "Permission denied", str(tmp_path / ".o.glsl.x.tmp"))

    monkeypatch.setattr(files.tempfile, "mkstemp", denied)
    assert main(["compile", "checker2", "-o", str(out), "--no-verify"]) == 2
    err = capsys.readouterr().err
    assert f"{out}: error: cannot write the output: Permission denied" in err and ".tmp" not in err


def test_numpy_warnings_do_not_leak(tmp_path: Path) -> None:
    shader = tmp_path / "big.glsl"
    shader.write_text("vec3 shade(vec2 p) { float a = 1e38 * 10.0; "
                      "return vec3(step(0.5, fract(p.x * a))); }\n")
    for args in (["check", str(shader)], ["compile", str(shader), "-o", str(tmp_path / "b.glsl")],
                 ["compile", "checker2", "-o", str(tmp_path / "c.glsl"), "--sigma", "1e300"]):
        done = run_cli(*args)
        assert done.returncode in (0, 2) and clean(done.stderr.decode()), done.stderr


def test_a_uniform_the_shader_lacks_is_an_error(tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "o.png"
    for flag, value in (("--uniform", "nosuch=1"), ("--texture", f"nosuch={tmp_path}/x.png")):
        assert main(["render", "checker2", "--res", "8", "-o", str(out), flag, value]) == 2
        err = capsys.readouterr().err
        assert f"{flag} nosuch=...: the shader has no uniform 'nosuch'" in err and clean(err)
    assert main(["eval", "checker2", *SMALL_EVAL, "--uniform", "nosuch=1"]) == 2
    assert "no uniform 'nosuch'" in capsys.readouterr().err and not out.exists()
    # Shadertoy's inputs may always be set, read by the shader or not
    assert main(["render", "checker2", "--res", "8", "-o", str(out), "--uniform", "iTime=2"]) == 0


def test_eval_json_has_no_bare_nan(tmp_path: Path) -> None:
    shader = tmp_path / "nan.glsl"
    shader.write_text("uniform float k;\n"
                      "vec3 shade(vec2 p) { return vec3(sqrt(-1.0 - p.x * p.x * k)); }\n")
    done = run_cli("eval", str(shader), *SMALL_EVAL, "--json", "--uniform", "k=1")
    assert done.returncode == 0, done.stderr

    def refuse(name: str) -> None:
        raise AssertionError(f"bare {name} in the JSON")

    record = json.loads(done.stdout, parse_constant=refuse)
    assert record["methods"]["1spp"]["l2"] is None and "methods/1spp/l2" in record["nonfinite"]
    assert "NaN or infinite" in record["nonfinite_reason"]


def test_a_fifo_in_the_cache_is_neither_read_nor_replaced(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import numpy as np

    from bandlimit.render.groundtruth import CacheKey, GroundTruthCache

    cache = GroundTruthCache(tmp_path / "fifo-cache")
    cache.directory.mkdir()
    key = CacheKey("a key")
    os.mkfifo(cache.path(key))
    image, hit = cache.get(key, lambda: np.ones((2, 2, 3)))
    assert not hit and image.shape == (2, 2, 3) and stat.S_ISFIFO(cache.path(key).stat().st_mode)
    assert "going on without it" in capsys.readouterr().err
