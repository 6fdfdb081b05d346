"""The HTML report: one self-contained file for one or more result directories.

Every image is inline (`data:image/png;base64`), there are no scripts and no external
references, so the file opens anywhere and can be mailed as it is. Per shader: the ground
truth, 1 spp, 16 spp and ours side by side, each with its false-colour error heat map and
L2; the table of every method; the error-versus-run-time plot (`plot.py`); the error-versus-
static-cost plot of every tune log with a Pareto front (`tune --pareto --log DIR/NAME.tune.json`)
in the result directory; ours' source.
"""

from __future__ import annotations

import base64
import json
import os
from collections.abc import Sequence
from html import escape
from importlib import resources
from pathlib import Path
from string import Template

import numpy as np

from bandlimit import __version__
from bandlimit.files import check_output_path, write_atomic
from bandlimit.render.images import DEFAULT_HEAT_MAX, heat_colors, png_bytes
from bandlimit.report.plot import equal_time, error_time_plot, pareto_data, pareto_plot
from bandlimit.report.results import (
    GROUND_TRUTH,
    OURS,
    ShaderResults,
    load_results,
    read_png,
    result_directories,
)

# The panels of the figure, in order; methods a directory lacks are left out.
PANELS = (GROUND_TRUTH, "1spp", "16spp", OURS)


def method_label(name: str, results: ShaderResults) -> str:
    if name == GROUND_TRUTH:
        return f"ground truth ({results.gt_spp} spp)"
    if name == OURS:
        return "band-limited (ours), 1 spp"
    if name == "1spp":
        return "1 spp (pixel centre)"
    if name.endswith("spp_stratified"):
        return f"{name[:-len('spp_stratified')]} spp (stratified)"
    if name.endswith("spp"):
        return f"{name[:-3]} spp (Gaussian)"
    return name


def data_uri(png: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def _img(path: Path, alt: str, css: str = "") -> str:
    cls = f' class="{css}"' if css else ""
    return f'<img{cls} src="{data_uri(read_png(path))}" alt="{escape(alt)}">'


def _heat_legend() -> str:
    ramp = heat_colors(np.tile(np.linspace(0.0, DEFAULT_HEAT_MAX, 256), (12, 1)))
    return (f'<div class="legend">error 0 <img src="{data_uri(png_bytes(ramp, bottom_up=False))}" '
            f'alt="heat map scale"> {DEFAULT_HEAT_MAX:g} and above (RGB distance)</div>')


def _figures(results: ShaderResults, views: int) -> str:
    rows = []
    for k in range(views):
        cells = []
        for name in PANELS:
            errors: tuple[Path, ...]
            if name == GROUND_TRUTH:
                images, errors, l2 = results.ground_truth_images, (), None
            elif name in results.methods:
                m = results.methods[name]
                images, errors = m.images, m.error_images
                l2 = m.per_view_l2[k] if k < len(m.per_view_l2) else m.l2
            else:
                continue
            if k >= len(images):
                continue
            label = method_label(name, results)
            parts = [_img(images[k], f"{label}, view {k}")]
            if k < len(errors):
                parts.append(_img(errors[k], f"error of {label}, view {k}", "heat"))
            caption = f"<b>{escape(label)}</b>" + (f"L2 {l2:.4f}" if l2 is not None
                                                   else "reference")
            cells.append(f"<figure>{''.join(parts)}<figcaption>{caption}</figcaption></figure>")
        rows.append(f'<p class="meta">view {k}</p><div class="grid">{"".join(cells)}</div>')
    return "\n".join(rows)


def _table(results: ShaderResults) -> str:
    base16 = results.methods.get("16spp")
    one = results.methods.get("1spp")
    head = ("<tr><th>method</th><th>L2</th><th>L2 / 16 spp</th><th>PSNR (dB)</th><th>ms</th>"
            "<th>time / 1 spp</th></tr>")
    order = sorted(results.methods.values(), key=lambda m: (m.name == OURS, m.ms))
    rows = []
    for m in order:
        ratio = f"{m.l2 / base16.l2:.3f}" if base16 and base16.l2 > 0 else "-"
        speed = f"{m.ms / one.ms:.2f}" if one and one.ms > 0 else "-"
        psnr = "exact" if m.psnr is None else f"{m.psnr:.2f}"
        cls = ' class="ours"' if m.name == OURS else ""
        rows.append(f"<tr{cls}><td>{escape(method_label(m.name, results))}</td><td>{m.l2:.4f}</td>"
                    f"<td>{ratio}</td><td>{psnr}</td><td>{m.ms:.2f}</td><td>{speed}</td></tr>")
    return f"<table>{head}{''.join(rows)}</table>"


def _equal_time_note(results: ShaderResults) -> str:
    ours = results.methods.get(OURS)
    if ours is None:
        return ""
    same = equal_time(results)
    if same is None:
        return ('<p>Ours is outside the range of supersampling run times measured, so there is '
                'no equal-time point on the curve.</p>')
    return (f"<p>At ours' frame time ({ours.ms:.2f} ms) supersampling affords about "
            f"{same.spp:.1f} samples per pixel, for an L2 of about {same.l2:.4f}: ours is "
            f"{same.l2 / ours.l2:.1f}&times; lower.</p>" if ours.l2 > 0 else "")


def _pareto_plots(results: ShaderResults) -> str:
    """The error–cost plot of each tune log in the result directory that holds a front."""
    parts = []
    for path in sorted(results.directory.glob("*.tune.json")):
        try:
            data = pareto_data(json.loads(path.read_text(encoding="utf-8")))
        except (OSError, ValueError, KeyError, TypeError, AttributeError):
            continue  # not a tune log of this format: nothing to draw
        if data is not None:
            rows = "".join(f"<tr><td><code>{escape(g)}</code></td><td>{e:.4f}</td><td>{ops}</td>"
                           f"<td>{ops / data.supersampled_ops:.2f}</td></tr>"
                           for g, e, ops in data.points)
            parts.append(f'<img src="{data_uri(pareto_plot(data, results.name))}" '
                         f'alt="error versus static cost of {escape(results.name)} '
                         f'({escape(path.name)})"><table><tr><th>genome</th><th>L2</th>'
                         f"<th>ops</th><th>ops / 16 spp</th></tr>{rows}</table>")
    return "\n".join(parts)


def shader_section(results: ShaderResults, views: int = 1) -> str:
    meta = "".join(f"; {escape(str(k))} {escape(str(v))}" for k, v in results.meta.items())
    info = (f"{escape(results.device)}; {results.resolution}&sup2;; {escape(results.views)} views; "
            f"ground truth {results.gt_spp} spp, noise floor {results.noise_floor:.4f}; frames "
            f"timed at {results.timing_resolution}&sup2;, {escape(results.clock)} clock{meta}")
    parts = [f'<h2 id="{escape(results.name)}">{escape(results.name)}</h2>',
             f'<p class="meta">{info}</p>', _figures(results, views), _heat_legend(),
             _table(results), _equal_time_note(results),
             f'<img src="{data_uri(error_time_plot(results))}" alt="error versus run time of '
             f'{escape(results.name)}">', _pareto_plots(results)]
    if results.candidate_source is not None:
        parts.append(f"<details><summary>band-limited source (ours)</summary>"
                     f"<pre>{escape(results.candidate_source)}</pre></details>")
    parts.append(f"<details><summary>original source (shade form)</summary>"
                 f"<pre>{escape(results.original_source)}</pre></details>")
    return "\n".join(parts)


def report_html(shaders: Sequence[ShaderResults], title: str = "bandlimit report",
                views: int = 1) -> str:
    """The report page for `shaders`, showing the first `views` views of each."""
    page = resources.files("bandlimit.report").joinpath("report.html")
    template = Template(page.read_text("utf-8"))
    names = ", ".join(escape(s.name) for s in shaders)
    summary = (f"bandlimit {__version__}: {len(shaders)} shader{'s' if len(shaders) != 1 else ''} "
               f"({names}). L2 is the mean per-pixel RGB distance to the ground truth, averaged "
               f"over the views; run times are medians of full-screen frames in one process.")
    body = "\n".join(shader_section(s, views) for s in shaders)
    return template.substitute(title=escape(title), summary=summary, body=body)


def write_report(result_dir: str | os.PathLike[str], output: str | os.PathLike[str],
                 title: str | None = None, views: int = 1) -> Path:
    """Read every result directory under `result_dir` and write the report to `output`."""
    directories = result_directories(result_dir)
    check_output_path(output, input_dirs=directories)  # never over results.json or an image
    shaders = load_results(result_dir)
    text = report_html(shaders, title or f"bandlimit report: {', '.join(s.name for s in shaders)}",
                       views)
    return write_atomic(output, text, input_dirs=directories)
