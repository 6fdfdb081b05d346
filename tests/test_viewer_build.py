"""The viewer page as generated (no browser): self-contained, valid GLSL ES 3.00 in every pane,
the scene and sample tables of the renderer, and diagnostics for bad input."""

from __future__ import annotations

import base64
import json
import re
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pytest

from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import load_shader
from bandlimit.glslang import errors
from bandlimit.render.sampling import Sampling, hash_salt, sample_table
from bandlimit.render.scene import SCENE, SCENE_VERSION
from bandlimit.render.webgl import TABLE_CAPACITY, VERTEX_SHADER, demote_outputs
from bandlimit.report.viewer import PANES, SPP_CHOICES, ViewerOptions, build_viewer
from bandlimit.shaders import builtin_path

CORPUS = Path(__file__).parent / "corpus" / "valid"


def page_data(page: str) -> dict:
    m = re.search(r'<script type="application/json" id="bandlimit-data">(.*?)</script>', page, re.S)
    assert m is not None
    return json.loads(m.group(1))


@pytest.fixture(scope="module")
def checker2_page() -> str:
    return build_viewer(builtin_path("checker2"))


def test_page_is_self_contained(checker2_page: str) -> None:
    assert "<script src" not in checker2_page and "<link" not in checker2_page
    assert not re.search(r"(src|href)\s*=", checker2_page)
    assert not re.search(r"https?://", checker2_page)
    assert checker2_page.count("</script>") == 2  # the data block and the inline viewer.js


def test_every_pane_is_valid_glsl_es(checker2_page: str) -> None:
    data = page_data(checker2_page)
    assert list(data["fragments"]) == list(PANES)
    for pane, text in data["fragments"].items():
        assert text.startswith("#version 300 es\nprecision highp float;")
        assert errors(text) == [], pane
    assert errors(VERTEX_SHADER, "vert") == []
    assert "shade_bl(p, dpdx, dpdy)" in data["fragments"]["ours"]
    assert "blr_accumulate" in data["fragments"]["supersampled"]


def test_scene_constants_are_render_scene(checker2_page: str) -> None:
    scene = page_data(checker2_page)["scene"]
    assert scene["version"] == SCENE_VERSION and scene["resolution"] == SCENE.resolution
    assert scene["train"] == len(SCENE.train)
    assert scene["views"] == [json.loads(json.dumps(asdict(v))) for v in SCENE.views("all")]


def test_sample_tables_are_the_renderers(checker2_page: str) -> None:
    tables = page_data(checker2_page)["tables"]
    assert sorted(map(int, tables)) == sorted(SPP_CHOICES)
    for n in SPP_CHOICES:
        sampling = Sampling("gaussian", n, 0)
        table = np.frombuffer(base64.b64decode(tables[str(n)]["data"]), dtype="<f4").reshape(-1, n, 4)
        full = sample_table(sampling)
        assert table.shape[0] == tables[str(n)]["sets"] == min(sampling.sets, TABLE_CAPACITY // n)
        assert np.array_equal(table, full[: table.shape[0]])
        assert tables[str(n)]["salt"] == hash_salt(sampling)
    assert tables["16"]["sets"] == Sampling("gaussian", 16, 0).sets  # the whole table up to 16 spp


def test_uniforms_and_textures_reach_the_page(tmp_path: Path) -> None:
    page = build_viewer(CORPUS / "uniforms_time.glsl",
                        options=ViewerOptions(uniforms={"u_scale": 2.5, "u_tint": (1.0, 0.5, 0.25)}))
    uniforms = page_data(page)["uniforms"]
    assert uniforms["u_scale"] == [2.5] and uniforms["u_tint"] == [1.0, 0.5, 0.25]
    # the renderer's fixed screen of screen-space shaders (docs/measurement.md)
    assert uniforms["iResolution"] == [512.0, 512.0, 1.0] and uniforms["iTime"] == [0.0]

    image = np.zeros((2, 3, 4), dtype=np.uint8)
    image[0] = 255  # the top row white
    page = build_viewer(CORPUS / "texture_shade.glsl", options=ViewerOptions(textures={"u_tex": image}))
    tex = page_data(page)["textures"]["u_tex"]
    rows = np.frombuffer(base64.b64decode(tex["data"]), dtype=np.uint8).reshape(2, 3, 4)
    assert (tex["width"], tex["height"]) == (3, 2)
    assert rows[1].min() == 255 and rows[0].max() == 0  # uploaded bottom row first, as the renderer


def test_sampler_without_texture_is_a_diagnostic() -> None:
    with pytest.raises(BandlimitError, match="u_tex"):
        build_viewer(CORPUS / "texture_shade.glsl")


def test_tuned_file_that_is_not_es_points_at_its_line(tmp_path: Path) -> None:
    text = compile_program(load_shader(builtin_path("checker2")), CompileOptions()).glsl
    lines = text.split("\n")
    at = next(i for i, line in enumerate(lines) if line.startswith("vec3 shade_bl(vec2 p, vec2 dpdx"))
    lines.insert(at, "const float bl_k = 1;")  # int to float: GLSL 330 converts, ES refuses
    bad = tmp_path / "bad.glsl"
    bad.write_text("\n".join(lines))
    with pytest.raises(BandlimitError) as exc:
        build_viewer(builtin_path("checker2"), bad)
    diag = exc.value.diagnostics[0]
    assert diag.span is not None and diag.span.line == at + 1
    assert "GLSL ES 3.00" in diag.message


def test_main_form_output_is_demoted() -> None:
    assert demote_outputs("layout(location = 0) out vec4 frag;\nout highp vec4 c;\nvoid f(out vec4 x);\n") == \
        "vec4 frag;\nhighp vec4 c;\nvoid f(out vec4 x);\n"
    compiled = compile_program(load_shader(CORPUS / "core330_main_out.glsl"), CompileOptions()).glsl
    assert re.search(r"^(layout.*)?out vec4 frag;", compiled, re.M)  # why demotion is needed


def test_cli_view(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["view", "checker2"]) == 0
    assert page_data((tmp_path / "checker2_view.html").read_text())["spp"] == 16
    compiled = tmp_path / "c.glsl"
    assert main(["compile", "checker2", "-o", str(compiled)]) == 0
    assert main(["view", "checker2", "--tuned", str(compiled), "-o", "t.html", "--spp", "64",
                 "--view", "7", "--res", "128"]) == 0
    data = page_data((tmp_path / "t.html").read_text())
    assert (data["spp"], data["view"], data["resolution"]) == (64, 7, 128)
    capsys.readouterr()
    assert main(["view", "checker2", "--spp", "3", "-o", "x.html"]) == 2
    assert main(["view", "checker2", "--view", "10", "-o", "x.html"]) == 2
    assert main(["view", "checker2", "--tuned", str(builtin_path("checker2")), "-o", "x.html"]) == 2
    err = capsys.readouterr().err
    assert "--spp must be one of" in err and "--view must be" in err and "defines no shade_bl" in err
    assert "Traceback" not in err and not (tmp_path / "x.html").exists()


def test_cli_view_open_hands_the_file_to_a_browser(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import webbrowser

    opened: list[str] = []
    monkeypatch.setattr(webbrowser, "open", lambda url: opened.append(url) or True)
    assert main(["view", "checker2", "-o", str(tmp_path / "v.html"), "--open"]) == 0
    assert opened == [(tmp_path / "v.html").resolve().as_uri()]


def test_markup_in_a_file_name_cannot_end_or_stall_the_data_block(tmp_path: Path) -> None:
    # issue 17 item 8: `<!--<script>` put the tokenizer in the script's escaped state, so the
    # data block never ended and the viewer never ran; `</script>` would have ended it early
    shader = tmp_path / "<!--<script>x.glsl"
    shader.write_text(builtin_path("checker2").read_text(encoding="utf-8"), encoding="utf-8")
    page = build_viewer(shader)
    m = re.search(r'<script type="application/json" id="bandlimit-data">(.*?)</script>', page, re.S)
    assert m is not None and "<" not in m.group(1)
    assert "<!--<script>x" in page_data(page)["title"]  # read back unchanged
