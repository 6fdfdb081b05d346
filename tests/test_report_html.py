"""The HTML report: one self-contained file (every image an inline PNG), per shader the four
panels with heat maps and L2, the table and the plot; it opens in Chromium without errors."""

from __future__ import annotations

import base64
import io
import re
import shutil
from pathlib import Path

import pytest
from PIL import Image
from test_report_results import small_results
from test_viewer_page import chromium, open_page

from bandlimit.cli import main
from bandlimit.report.html import report_html, write_report
from bandlimit.report.results import load_results

IMG = re.compile(r"<img\b[^>]*\bsrc=\"([^\"]*)\"")
# per view: ground truth, 1 spp, 16 spp, ours and three heat maps; then the scale and the plot
IMAGES_PER_VIEW, IMAGES_PER_SHADER = 7, 2


@pytest.fixture(scope="module")
def result_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("report") / "checker2"
    small_results(out, tmp_path_factory.mktemp("cache"))
    return out


def test_report_is_self_contained(result_dir: Path, tmp_path: Path) -> None:
    path = write_report(result_dir, tmp_path / "report.html")
    text = path.read_text()
    sources = IMG.findall(text)
    assert len(sources) == IMAGES_PER_VIEW + IMAGES_PER_SHADER
    for src in sources:
        assert src.startswith("data:image/png;base64,")
        with Image.open(io.BytesIO(base64.b64decode(src.split(",", 1)[1]))) as image:
            image.verify()
    assert "<script" not in text and "<link" not in text and not re.search(r"https?://", text)
    assert not re.search(r"\bhref\s*=", text)


def test_report_shows_the_numbers(result_dir: Path) -> None:
    [results] = load_results(result_dir)
    text = report_html([results])
    for name in ("ground truth (64 spp)", "1 spp (pixel centre)", "16 spp (Gaussian)",
                 "band-limited (ours), 1 spp", "64 spp (Gaussian)", "16 spp (stratified)"):
        assert name in text
    assert f"L2 {results.methods['bandlimited'].per_view_l2[0]:.4f}" in text
    assert f"{results.methods['1spp'].l2:.4f}" in text
    assert text.count("<tr") == len(results.methods) + 1
    assert "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)" in text  # ours' source, escaped or not
    assert "written by test" in text  # the writer's meta


def test_more_views_and_more_shaders(result_dir: Path, tmp_path: Path) -> None:
    shutil.copytree(result_dir, tmp_path / "a")
    shutil.copytree(result_dir, tmp_path / "b")
    text = write_report(tmp_path, tmp_path / "r.html", views=3).read_text()
    assert len(IMG.findall(text)) == 2 * (3 * IMAGES_PER_VIEW + IMAGES_PER_SHADER)


def test_cli_report(result_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(result_dir), "-o", str(tmp_path / "r.html"), "--title", "T <1>"]) == 0
    assert "<title>T &lt;1&gt;</title>" in (tmp_path / "r.html").read_text()
    assert main(["report", str(tmp_path / "nothing"), "-o", str(tmp_path / "x.html")]) == 2
    assert "no such directory" in capsys.readouterr().err
    assert not (tmp_path / "x.html").exists()


@pytest.mark.slow
def test_report_opens_in_chromium_with_every_image(result_dir: Path, tmp_path: Path) -> None:
    path = write_report(result_dir, tmp_path / "report.html", views=2)
    with chromium() as context:
        opened = open_page(context, path)
        opened.page.wait_for_load_state("load")
        images = opened.page.evaluate(
            "[...document.images].map(i => [i.complete, i.naturalWidth, i.naturalHeight, i.alt])")
        assert len(images) == 2 * IMAGES_PER_VIEW + IMAGES_PER_SHADER
        broken = [alt for complete, w, h, alt in images if not (complete and w > 0 and h > 0)]
        assert broken == []
        assert opened.problems() == []
