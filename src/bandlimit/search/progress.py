"""Progress of a tune: a silent base class the pipeline calls, and rich bars on stderr.

The pipeline reports stages (`stage`), their progress (`update`) and every candidate rendered
(`evaluated`, the fitness hook). A KeyboardInterrupt raised from any of them is an interrupt
of the search like Ctrl-C, which the tests rely on.
"""

from __future__ import annotations

from types import TracebackType

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TaskID,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)


class TuneProgress:
    """Receives progress; does nothing. Subclass to show or record it."""

    def stage(self, name: str, total: int | None) -> None:
        """A stage begins (`total` steps, None when unknown)."""

    def update(self, done: int, total: int | None = None, best: float | None = None) -> None:
        """`done` steps of the current stage are complete; `best` is its best error so far."""

    def evaluated(self, seconds: float) -> None:
        """One candidate was rendered and scored, in `seconds`."""

    def __enter__(self) -> TuneProgress:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        return None


class RichProgress(TuneProgress):
    """One bar per stage on stderr, with the best error and the candidates per second (on a
    terminal; elsewhere one line as each stage begins)."""

    def __init__(self, console: Console | None = None) -> None:
        columns = (TextColumn("{task.description:<14}"), BarColumn(), MofNCompleteColumn(),
                   TextColumn("{task.fields[note]}"), TimeElapsedColumn(), TimeRemainingColumn())
        self._console = console or Console(stderr=True)
        self._bars = Progress(*columns, console=self._console, transient=True)
        self._task: TaskID | None = None
        self._evaluations, self._seconds = 0, 0.0
        self._best: float | None = None

    def __enter__(self) -> RichProgress:
        self._bars.start()
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self._bars.stop()

    def _note(self) -> str:
        rate = f"{self._evaluations / self._seconds:.0f}/s" if self._seconds > 0 else ""
        best = f"best {self._best:.4f}" if self._best is not None else ""
        return "  ".join(part for part in (best, rate) if part)

    def stage(self, name: str, total: int | None) -> None:
        if not self._console.is_terminal:  # no live bars in a log file or pipe: one line a stage
            self._console.print(f"{name}...", highlight=False)
        if self._task is not None:
            self._bars.update(self._task, visible=False)
        self._best = None
        self._task = self._bars.add_task(name, total=total, note="")

    def update(self, done: int, total: int | None = None, best: float | None = None) -> None:
        if self._task is None:
            return
        if best is not None:
            self._best = best
        fields: dict[str, object] = {"completed": done, "note": self._note()}
        if total is not None:
            fields["total"] = total
        self._bars.update(self._task, **fields)  # type: ignore[arg-type]

    def evaluated(self, seconds: float) -> None:
        self._evaluations += 1
        self._seconds += seconds
