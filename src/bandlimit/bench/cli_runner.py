"""Running `bandlimit` commands for the CLI fuzz target: in a worker process, or as a subprocess.

`WorkerRunner(main)` runs the command's `main(argv)` in a long-lived worker process (started
with `spawn`, so no GL context or thread is inherited) with stdout and stderr captured, an
uncaught exception printed as the interpreter would print it ("Traceback ..."), and
`SystemExit` turned into its exit code; a call past its timeout kills the worker (a new one
starts on the next call), as does one that grows the worker past `memory_mib`. This is about
ten times faster than a fresh interpreter per call. The worker's `TMPDIR` (and `tempfile`'s
directory) and `BANDLIMIT_CACHE` are private directories the caller names, so a stray
temporary file can be seen and no fuzzed ground truth fills the user's cache.

`SubprocessRunner()` runs `python -m bandlimit.cli` each time: the real command, to confirm a
failure the worker found (state a previous call left in the worker cannot explain it).

The bench layer may not import the CLI, so the caller hands `bandlimit.cli.main` in.
"""

from __future__ import annotations

import contextlib
import io
import multiprocessing
import os
import resource
import subprocess
import sys
import time
import traceback
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any, Protocol

Main = Callable[[Sequence[str]], int]
# A run past its timeout counts as a hang once it has also used that much CPU time (this
# machine may be shared: a slow run under load is not a hang), or at HARD_LIMIT × the timeout.
HARD_LIMIT = 6.0
_TICKS = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


def cpu_seconds(pid: int) -> float | None:
    """User + system CPU time of process `pid` and its waited-for children (Linux /proc)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    return sum(int(x) for x in fields[11:15]) / _TICKS


def wait_for(ready: Callable[[float], bool], pid: int, timeout: float) -> bool:
    """Wait until `ready(seconds)` is true; False once the run counts as a hang."""
    start = time.perf_counter()
    cpu0 = cpu_seconds(pid)
    if ready(timeout):
        return True
    while time.perf_counter() - start < HARD_LIMIT * timeout:
        cpu = cpu_seconds(pid)
        if cpu is None or cpu0 is None or cpu - cpu0 >= timeout:
            return False
        if ready(0.5):
            return True
    return False


@dataclass(frozen=True)
class Outcome:
    rc: int  # the exit code; -N for a worker or process killed by signal N
    stdout: str
    stderr: str
    seconds: float
    timed_out: bool = False
    peak_mib: float = 0.0  # the worker's peak resident size so far (0 when not known)


class Runner(Protocol):
    def run(self, argv: Sequence[str], timeout: float) -> Outcome: ...

    def close(self) -> None: ...


def call_main(main: Main, argv: Sequence[str]) -> tuple[int, str, str]:
    """`main(argv)` with stdout and stderr captured, as a process would exit from it."""
    out, err = io.StringIO(), io.StringIO()
    # a fresh warnings registry per call: each warning shows as in a fresh process
    with warnings.catch_warnings(), contextlib.redirect_stdout(out), \
            contextlib.redirect_stderr(err):
        warnings.simplefilter("default")
        try:
            rc = main(list(argv))
        except SystemExit as exc:
            rc = _exit_code(exc.code, err)
        except BaseException:  # what the interpreter prints for an uncaught exception
            traceback.print_exc(file=err)
            rc = 1
    return int(rc), out.getvalue(), err.getvalue()


def _exit_code(code: object, err: io.StringIO) -> int:
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=err)
    return 1


def _peak_mib() -> float:
    """The worker's own peak resident size: its address space's high-water mark (`VmHWM`).
    `getrusage`'s maxrss also keeps the spawning parent's at the exec, so a worker of a 3-GB
    pytest process read 3 GB on its first call and was restarted after every call."""
    with contextlib.suppress(OSError):
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _serve(conn: Connection, main: Main, tmp: str, cache: str) -> None:
    """The worker's loop: run each argv it receives, send back (rc, stdout, stderr, peak)."""
    import tempfile

    os.environ["TMPDIR"] = tmp
    os.environ["BANDLIMIT_CACHE"] = cache
    tempfile.tempdir = tmp
    # native libraries (Mesa) may write to the descriptors directly: keep that out of the run
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    while True:
        try:
            argv = conn.recv()
        except EOFError:
            return
        if argv is None:
            return
        rc, out, err = call_main(main, argv)
        conn.send((rc, out, err, _peak_mib()))


class WorkerRunner:
    """`main(argv)` in a worker process; killed and restarted after a timeout or a crash."""

    def __init__(self, main: Main, tmp: Path, cache: Path, memory_mib: float = 3000.0) -> None:
        self.main, self.tmp, self.cache, self.memory_mib = main, tmp, cache, memory_mib
        self._ctx = multiprocessing.get_context("spawn")
        self._proc: Any = None
        self._conn: Connection | None = None
        self.starts = 0

    def _start(self) -> Connection:
        if self._conn is None or self._proc is None or not self._proc.is_alive():
            self.close()
            parent, child = self._ctx.Pipe()
            self._proc = self._ctx.Process(target=_serve, daemon=True,
                                           args=(child, self.main, str(self.tmp), str(self.cache)))
            self._proc.start()
            child.close()
            self._conn = parent
            self.starts += 1
        return self._conn

    def warm_up(self, argv: Sequence[str]) -> None:
        """Start the worker and run `argv` once, so imports do not count against a timeout."""
        self.run(argv, timeout=120.0)

    def run(self, argv: Sequence[str], timeout: float) -> Outcome:
        conn = self._start()
        start = time.perf_counter()
        conn.send(list(argv))
        ready = wait_for(conn.poll, self._proc.pid, timeout)
        seconds = time.perf_counter() - start
        if not ready:
            self.close()
            return Outcome(-9, "", "", seconds, timed_out=True)
        try:
            rc, out, err, peak = conn.recv()
        except (EOFError, ConnectionError):  # the worker died: wait for its exit status
            self._proc.join(5)
            code = self._proc.exitcode
            self.close()
            return Outcome(code if code is not None else -1, "", "", seconds)
        if peak > self.memory_mib:  # a fresh worker, so the next case's peak is its own
            self.close()
        return Outcome(rc, out, err, seconds, peak_mib=peak)

    def close(self) -> None:
        if self._proc is not None and self._proc.is_alive():
            self._proc.kill()
        if self._proc is not None:
            self._proc.join(5)
            if self._proc.exitcode is None:  # the kill did not reach it yet; never wait long
                self._proc.kill()
        if self._conn is not None:
            self._conn.close()
        self._proc, self._conn = None, None


class SubprocessRunner:
    """`python -m bandlimit.cli ARGV` in a fresh interpreter per call."""

    def __init__(self, tmp: Path, cache: Path, python: str = sys.executable) -> None:
        self.python = python
        self.env = {**os.environ, "TMPDIR": str(tmp), "BANDLIMIT_CACHE": str(cache),
                    "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}

    def run(self, argv: Sequence[str], timeout: float) -> Outcome:
        start = time.perf_counter()
        with subprocess.Popen([self.python, "-m", "bandlimit.cli", *argv], env=self.env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE) as proc:
            found: list[tuple[bytes, bytes]] = []

            def ready(seconds: float) -> bool:
                try:
                    found.append(proc.communicate(timeout=seconds))
                except subprocess.TimeoutExpired:
                    return False
                return True

            if not wait_for(ready, proc.pid, timeout):
                proc.kill()
                out, err = proc.communicate()
                return Outcome(-9, _text(out), _text(err), time.perf_counter() - start,
                               timed_out=True)
        out, err = found[0]
        return Outcome(proc.returncode, _text(out), _text(err), time.perf_counter() - start)

    def close(self) -> None:
        pass


def _text(data: bytes | str | None) -> str:
    if isinstance(data, str):
        return data
    return (data or b"").decode("utf-8", "replace")
