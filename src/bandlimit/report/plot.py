"""The error-versus-run-time plot: supersampling at 1..64 spp against the band-limited shader.

Both axes are logarithmic; the supersampling points are joined in order of their sample
count, the band-limited shader is one marked point, and the ground truth's noise floor is a
dashed line (no method can measure below it). Reading the curve at ours' run time gives the
equal-time comparison: the error supersampling reaches in the same time.

The error–cost plot (`pareto_plot`, as Yang & Barnes 2018 draw theirs): a tune log's Pareto
front of training L2 against static cost relative to 16 spp, with 16 spp itself and the
returned output marked.
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import FormatStrFormatter, LogLocator, NullFormatter

from bandlimit.report.results import OURS, ShaderResults


@dataclass(frozen=True)
class EqualTime:
    """Supersampling interpolated (log-log) to ours' run time."""

    spp: float  # the fractional sample count that takes as long as ours
    l2: float  # its error


def curve_points(results: ShaderResults) -> list[tuple[int, float, float]]:
    """(spp, ms, L2) of every supersampling count that was measured, by count."""
    points = []
    for k in results.curve:
        m = results.methods.get(results.curve_method(k))
        if m is not None:
            points.append((k, m.ms, m.l2))
    return points


def equal_time(results: ShaderResults) -> EqualTime | None:
    """Supersampling at ours' frame time, from the first curve segment whose times bracket it;
    None without a candidate or when ours is faster than the fewest samples or slower than
    the most (the curve says nothing there)."""
    ours = results.methods.get(OURS)
    points = curve_points(results)
    if ours is None or len(points) < 2:
        return None
    t = math.log(ours.ms)
    for (k0, ms0, e0), (k1, ms1, e1) in zip(points, points[1:]):
        lo, hi = math.log(ms0), math.log(ms1)
        if min(lo, hi) <= t <= max(lo, hi):
            a = 0.0 if hi == lo else (t - lo) / (hi - lo)
            spp = math.exp((1 - a) * math.log(k0) + a * math.log(k1))
            l2 = math.exp((1 - a) * math.log(max(e0, 1e-12)) + a * math.log(max(e1, 1e-12)))
            return EqualTime(spp, l2)
    return None


def error_time_plot(results: ShaderResults, dpi: int = 110) -> bytes:
    """The plot as PNG bytes."""
    fig = Figure(figsize=(5.6, 3.8), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    points = curve_points(results)
    if points:
        spp, ms, l2 = (np.array(c, dtype=float) for c in zip(*points))
        ax.plot(ms, l2, "o-", color="#3465a4", label="supersampling (Gaussian)")
        for k, x, y in zip(spp, ms, l2):
            ax.annotate(f"{int(k)}", (x, y), textcoords="offset points", xytext=(4, 4),
                        fontsize=8, color="#3465a4")
    ours = results.methods.get(OURS)
    if ours is not None:
        ax.plot([ours.ms], [ours.l2], "*", markersize=15, color="#cc0000",
                label="band-limited (ours)")
        ax.axvline(ours.ms, color="#cc0000", linewidth=0.8, alpha=0.4)
        same = equal_time(results)
        if same is not None:
            ax.plot([ours.ms], [same.l2], "s", color="#3465a4", markerfacecolor="none",
                    label=f"supersampling at equal time (~{same.spp:.1f} spp)")
    if results.noise_floor > 0:
        ax.axhline(results.noise_floor, color="0.5", linestyle="--", linewidth=0.8,
                   label="ground-truth noise floor")
    ax.set_xscale("log")
    ax.set_yscale("log")
    for axis in (ax.xaxis, ax.yaxis):  # plain numbers at 1, 2, 5 per decade: a short range reads
        axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(FormatStrFormatter("%g"))
        axis.set_minor_formatter(NullFormatter())
    size = f", {results.timing_resolution}\u00b2" if results.timing_resolution else ""
    ax.set_xlabel(f"frame time (ms, {results.clock} clock{size})")
    ax.set_ylabel("L2 error vs ground truth")
    ax.set_title(f"{results.name}: error vs run time", fontsize=10)
    return _png(fig, ax)


def _png(fig: Figure, ax: Any) -> bytes:
    """The figure as PNG bytes, with the grid and legend every plot here draws."""
    ax.grid(True, which="both", linewidth=0.3, alpha=0.5)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


@dataclass(frozen=True)
class ParetoData:
    """A tune log's Pareto front (`tune --pareto`): (genome, L2, ops) by increasing cost, the
    16-spp loop's ops and L2, and the returned output's (genome, ops)."""

    points: tuple[tuple[str, float, int], ...]
    supersampled_ops: int
    supersampled_l2: float | None
    chosen: tuple[str, int] | None


def pareto_data(log: Mapping[str, Any]) -> ParetoData | None:
    """The front of a tune log object (`search/log.py`), or None where it has none."""
    cost = log.get("cost") or {}
    front = [(str(p["genome"]), float(p["error"]), int(p["ops"]))
             for p in cost.get("pareto") or [] if p.get("error") is not None]
    if not front or not cost.get("16spp_ops"):
        return None
    base = next((e.get("train") for name, e in (log.get("errors") or {}).items()
                 if name.endswith("spp")), None)
    result = log.get("result") or {}
    chosen = (str(result["genome"]), int(cost["ops"])) if "genome" in result else None
    return ParetoData(tuple(front), int(cost["16spp_ops"]), base, chosen)


def pareto_plot(data: ParetoData, title: str, dpi: int = 110) -> bytes:
    """Training L2 against static cost over 16 spp's, the front as a staircase (log L2)."""
    fig = Figure(figsize=(5.6, 3.8), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    x = np.array([ops for _, _, ops in data.points], dtype=float) / data.supersampled_ops
    y = np.maximum(np.array([e for _, e, _ in data.points], dtype=float), 1e-6)
    ax.step(x, y, "o-", where="post", color="#3465a4", label="Pareto front (ours)")
    for (genome, _, _), xi, yi in zip(data.points, x, y):
        ax.annotate(genome, (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7,
                    color="#3465a4")
    if data.supersampled_l2 is not None and data.supersampled_l2 > 0:
        ax.plot([1.0], [data.supersampled_l2], "s", color="0.3", label="16 spp")
    if data.chosen is not None:
        ax.axvline(data.chosen[1] / data.supersampled_ops, color="#cc0000", linewidth=0.8,
                   alpha=0.5, label=f"returned ({data.chosen[0]})")
    ax.set_yscale("log")
    ax.set_xlabel("static cost / 16 spp (SPIR-V ops, heaviest path)")
    ax.set_ylabel("L2 error (training views)")
    ax.set_title(f"{title}: error vs static cost", fontsize=10)
    return _png(fig, ax)
