"""Run time of full-screen frames: the median of ≥ 20 frames after warm-up.

Methods are timed round-robin (one frame of each per round), so a change in the machine's
load during the measurement affects all of them alike.

On a CPU rasterizer (llvmpipe) timer queries are wrong, so a frame is the wall clock from a
`finish()` before it to a `finish()` after it; on a hardware GPU it is a `GL_TIME_ELAPSED`
query around the frame's draws. Absolute times depend on the device and on what else runs;
compare methods by ratios measured in the same process, at the same resolution.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Literal

import moderngl

from bandlimit.defaults import TIMING_FRAMES
from bandlimit.render.context import gl_context, is_software


@dataclass(frozen=True)
class Timing:
    median_ms: float
    frames_ms: tuple[float, ...]
    clock: Literal["wall", "gpu"]


def time_methods(runs: Mapping[str, Callable[[], None]], frames: int = TIMING_FRAMES,
                 warmup: int = 3,
                 ctx: moderngl.Context | None = None,
                 on_frame: Callable[[], None] | None = None) -> dict[str, Timing]:
    """Each `run()` issues the draws of one frame of a method; `warmup` untimed frames each,
    then `frames` timed rounds. `on_frame()` is called after every timed frame."""
    if frames < 1:
        raise ValueError("need at least one timed frame")
    ctx = ctx or gl_context()
    for run in runs.values():
        for _ in range(warmup):
            run()
    ctx.finish()
    software = is_software(ctx)
    query = None if software else ctx.query(time=True)
    samples: dict[str, list[float]] = {name: [] for name in runs}
    for _ in range(frames):
        for name, run in runs.items():
            samples[name].append(_frame_ms(run, ctx, query))
            if on_frame:
                on_frame()
    clock: Literal["wall", "gpu"] = "wall" if software else "gpu"
    return {name: Timing(statistics.median(ms), tuple(ms), clock) for name, ms in samples.items()}


def _frame_ms(run: Callable[[], None], ctx: moderngl.Context,
              query: moderngl.Query | None) -> float:
    if query is None:
        start = time.perf_counter()
        run()
        ctx.finish()
        return (time.perf_counter() - start) * 1e3
    with query:
        run()
    return query.elapsed / 1e6  # nanoseconds; reading it waits for the result
