"""Where a batch's jobs run: in this process, in local worker processes, or on a Ray cluster.

`run_jobs(work, jobs, placement)` calls `work(job)` once per job and yields `(index, outcome)`
as each finishes, in finishing order (the caller puts them back in job order). `work` must be
a module-level function and its jobs and outcomes picklable: they cross process boundaries.

- serial (`workers=1`, no Ray): in this process, one after another, on its GL context.
- local (`workers=N`): a pool of N processes started with the *spawn* method. A forked child
  would inherit the parent's GL context (`render.context.gl_context` is cached per process)
  and its driver threads, which EGL does not survive; a spawned one imports bandlimit afresh
  and creates its own context on its first render.
- Ray (`ray=ADDRESS`): one Ray task per job, `ray.init(address=ADDRESS)`: `auto` joins the
  cluster this machine belongs to, `local` starts a private one here, `HOST:PORT` or
  `ray://HOST:PORT` names one. Ray is an optional extra (`pip install bandlimit[cluster]`),
  imported only here and only when asked for.

A worker that dies (a driver crash kills the process, not a Python exception) fails the jobs
that were on it; the caller's `work` catches ordinary exceptions itself.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, TypeVar

from bandlimit.diagnostics import BandlimitError, Diagnostic

J = TypeVar("J")
R = TypeVar("R")


@dataclass(frozen=True)
class Placement:
    """Where the jobs run: `workers` local processes (1: this process), or Ray at `ray`."""

    workers: int = 1
    ray: str | None = None

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise ValueError("a batch needs at least one worker")
        if self.ray is not None and self.workers != 1:
            raise ValueError("--jobs and --ray exclude each other: Ray places the jobs itself")

    def describe(self) -> str:
        if self.ray is not None:
            return f"on Ray at {self.ray}"
        return "in this process" if self.workers == 1 else f"in {self.workers} worker processes"


SERIAL = Placement()


class WorkerLost(Exception):
    """The process running a job died before it returned."""


def run_jobs(work: Callable[[J], R], jobs: Sequence[J], placement: Placement
             ) -> Iterator[tuple[int, R | WorkerLost]]:
    """`(index, work(jobs[index]))` for every job, as each finishes."""
    if placement.ray is not None:
        import_ray()  # before the first job: a missing extra is a diagnostic, not a late error
    if not jobs:
        return iter(())
    if placement.ray is not None:
        return _on_ray(work, jobs, placement.ray)
    if placement.workers == 1:
        return ((i, work(job)) for i, job in enumerate(jobs))
    return _in_processes(work, jobs, min(placement.workers, len(jobs)))


def _in_processes(work: Callable[[J], R], jobs: Sequence[J], workers: int
                  ) -> Iterator[tuple[int, R | WorkerLost]]:
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        futures: dict[Future[R], int] = {pool.submit(work, job): i for i, job in enumerate(jobs)}
        try:
            for future in as_completed(futures):
                try:
                    yield futures[future], future.result()
                except BrokenProcessPool as exc:
                    yield futures[future], WorkerLost(f"a worker process died: {exc}")
        finally:  # an interrupt or an abandoned generator: drop what has not started
            for future in futures:
                future.cancel()


def import_ray() -> Any:
    """The `ray` module, or a diagnostic that says how to install it."""
    try:
        import ray  # an optional extra: imported only when --ray asks for it
    except ImportError:
        raise BandlimitError([Diagnostic(
            "--ray needs Ray, which is not installed", path="--ray",
            hint="pip install 'bandlimit[cluster]' (or run locally with --jobs N)")]) from None
    return ray


def _on_ray(work: Callable[[J], R], jobs: Sequence[J], address: str
            ) -> Iterator[tuple[int, R | WorkerLost]]:
    ray = import_ray()
    started = not ray.is_initialized()
    if started:
        try:
            ray.init(address=address, include_dashboard=False, log_to_driver=False)
        except (ConnectionError, ValueError, RuntimeError) as exc:
            raise BandlimitError([Diagnostic(f"cannot reach a Ray cluster at {address!r}: {exc}",
                                             path="--ray",
                                             hint="auto joins this machine's cluster "
                                                  "(`ray start --head` first); local starts "
                                                  "one here")]) from None
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(work)
        pending = {remote.remote(job): i for i, job in enumerate(jobs)}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            index = pending.pop(done[0])
            try:
                yield index, ray.get(done[0])
            except ray.exceptions.RayError as exc:
                yield index, WorkerLost(f"the Ray task failed: {str(exc).splitlines()[0]}")
    finally:
        if started:
            ray.shutdown()
