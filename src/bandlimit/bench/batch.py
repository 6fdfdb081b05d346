"""`bandlimit tune DIR -o OUTDIR`: tune every shader file of a directory (docs/scale.md).

Each shader under DIR (recursively, `corpus.shader_files`) is one job: load it, `tune` it,
and hand back its band-limited GLSL and JSON log as text. The jobs run where `pool.Placement`
says (this process, N spawned workers, or Ray); this process alone writes OUTDIR, so a Ray
cluster needs no shared file system. OUTDIR mirrors DIR: `a/b.glsl` → `OUTDIR/a/b.glsl` and
`OUTDIR/a/b.tune.json`.

Deterministic: every job gets the same options and seed whatever the placement, and a batch
takes no wall-clock budget (`TuneOptions.budget_s` must be None): the search is bounded by its
evaluation counts (population × generations × restarts, Nelder–Mead restarts × evaluations),
so the GLSL a shader gets does not depend on how fast or how loaded its worker is. The logs'
timings and evaluations per second do.

Up to date: `OUTDIR/.bandlimit-batch.json` records, per shader, a SHA-256 over its source,
the options and bandlimit's version, and the SHA-256 of the GLSL written. A re-run skips a
shader whose key is unchanged and whose output is still the file it wrote; any edit to the
source, a changed option, a new version, or an output deleted or edited re-tunes it.

A shader that fails (a diagnostic, a crash, a worker that died) is reported and the rest go
on; its old output, if any, stays, and it is not recorded as up to date. Ctrl-C stops the
batch: a tune it interrupted is not written (a partial search would pass for a finished one).
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path

from bandlimit import __version__
from bandlimit.bench.corpus import shader_files
from bandlimit.bench.pool import SERIAL, Placement, WorkerLost, run_jobs
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.files import write_atomic
from bandlimit.search.tune import TuneOptions

MANIFEST = ".bandlimit-batch.json"
MANIFEST_FORMAT = 1
Events = Callable[[str], None]
DEFAULT_OPTIONS = TuneOptions()


@dataclass(frozen=True)
class TuneJob:
    """One shader to tune: what a worker needs, all picklable."""

    name: str  # its path under DIR (`a/b.glsl`), as the manifest and the progress name it
    path: str
    source: bytes
    options: TuneOptions
    entry: str | None


@dataclass(frozen=True)
class TuneOutcome:
    name: str
    glsl: str = ""
    log: str = ""  # the JSON log's text
    summary: str = ""  # one line: the errors, for the progress line
    error: str = ""  # empty when it worked
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.error


@dataclass(frozen=True)
class BatchResult:
    tuned: tuple[str, ...]
    skipped: tuple[str, ...]  # up to date
    failed: Mapping[str, str] = field(default_factory=dict)  # name -> first line of the error
    seconds: float = 0.0

    @property
    def total(self) -> int:
        return len(self.tuned) + len(self.skipped) + len(self.failed)


def options_key(source: bytes, options: TuneOptions, entry: str | None) -> str:
    """The content hash that says a shader's output is up to date."""
    described = json.dumps({"options": asdict(options), "entry": entry, "bandlimit": __version__},
                           sort_keys=True, default=str)
    digest = hashlib.sha256()
    digest.update(hashlib.sha256(source).digest())
    digest.update(described.encode())
    return digest.hexdigest()


def _sha256(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _first_line(exc: BaseException) -> str:
    lines = str(exc).strip().splitlines()
    return lines[0] if lines else type(exc).__name__


def tune_job(job: TuneJob) -> TuneOutcome:
    """Run one job (in whichever process it landed in): never raises for a bad shader."""
    from bandlimit.front.glsl import load_shader
    from bandlimit.search.log import tune_log
    from bandlimit.search.tune import tune
    from bandlimit.search.verify import stand_in_textures

    start = time.monotonic()
    try:
        program = load_shader(Path(job.path), entry=job.entry)
        result = tune(program, job.options, textures=stand_in_textures(program, None))
    except BandlimitError as exc:
        return TuneOutcome(job.name, error=_first_line(exc), seconds=time.monotonic() - start)
    except Exception as exc:  # noqa: BLE001 -- one shader's bug must not stop the batch
        return TuneOutcome(job.name, error=f"{type(exc).__name__}: {_first_line(exc)}",
                           seconds=time.monotonic() - start)
    if result.stopped_early == "interrupted":  # Ctrl-C reached this worker: not a result
        return TuneOutcome(job.name, error="interrupted", seconds=time.monotonic() - start)
    tuned = result.errors["tuned"]
    summary = (f"{sum(result.genome)}/{len(result.genome)} sites, L2 train {tuned.train:.4f} "
               f"validation {tuned.validation:.4f}")
    log = json.dumps(tune_log(result, job.name), indent=1) + "\n"
    return TuneOutcome(job.name, result.glsl, log, summary, seconds=time.monotonic() - start)


def _read_manifest(out_dir: Path) -> dict[str, dict[str, str]]:
    try:
        data = json.loads((out_dir / MANIFEST).read_text())
    except (OSError, ValueError):
        return {}  # none yet, or unreadable: everything is re-tuned, nothing is lost
    if not isinstance(data, dict) or data.get("format") != MANIFEST_FORMAT:
        return {}
    shaders = data.get("shaders")
    return shaders if isinstance(shaders, dict) else {}


def _write_manifest(out_dir: Path, entries: Mapping[str, dict[str, str]]) -> None:
    document = {"format": MANIFEST_FORMAT, "shaders": dict(sorted(entries.items()))}
    write_atomic(out_dir / MANIFEST, json.dumps(document, indent=1) + "\n")


def output_paths(out_dir: Path, name: str) -> tuple[Path, Path]:
    """The GLSL and the log a shader named `name` (its path under DIR) gets."""
    glsl = out_dir / name
    return glsl, glsl.with_suffix(".tune.json")


def _up_to_date(out_dir: Path, job: TuneJob, entry: Mapping[str, str] | None) -> bool:
    if not entry or entry.get("key") != options_key(job.source, job.options, job.entry):
        return False
    glsl, log = output_paths(out_dir, job.name)
    try:
        return log.is_file() and _sha256(glsl.read_text("utf-8")) == entry.get("output")
    except (OSError, UnicodeDecodeError):
        return False


def _jobs(directory: Path, options: TuneOptions, entry: str | None) -> list[TuneJob]:
    jobs = []
    for path in shader_files(directory):
        name = path.relative_to(directory).as_posix()
        jobs.append(TuneJob(name, str(path), path.read_bytes(), options, entry))
    return jobs


def check_batch(directory: Path, out_dir: Path, options: TuneOptions) -> None:
    """Refuse a batch that could not be deterministic or would write into its own input."""
    if options.budget_s is not None:
        raise BandlimitError([Diagnostic(
            "a directory is tuned without a wall-clock budget", path="--budget",
            hint="a time budget makes each result depend on its worker's speed; bound the "
                 "search with --population, --generations, --restarts and --simplex-restarts")])
    if not directory.is_dir():
        raise BandlimitError([Diagnostic(f"no directory {directory}", path=str(directory))])
    if str(out_dir) == "-" or out_dir.is_file():
        raise BandlimitError([Diagnostic("a directory's outputs go to a directory",
                                         path=str(out_dir), hint="give -o a directory")])
    inside = out_dir.resolve()
    if inside == directory.resolve() or directory.resolve() in inside.parents:
        raise BandlimitError([Diagnostic("the output directory lies inside the shaders' "
                                         "directory", path=str(out_dir),
                                         hint="a re-run would tune the outputs as inputs; "
                                              "give -o a directory outside it")])


def tune_directory(directory: Path, out_dir: Path, options: TuneOptions = DEFAULT_OPTIONS, *,
                   placement: Placement = SERIAL, entry: str | None = None,
                   events: Events = lambda line: None) -> BatchResult:
    """Tune every shader file under `directory` into `out_dir`, skipping those up to date."""
    start = time.monotonic()
    check_batch(directory, out_dir, options)
    manifest = _read_manifest(out_dir)
    jobs = _jobs(directory, options, entry)
    skipped = tuple(j.name for j in jobs if _up_to_date(out_dir, j, manifest.get(j.name)))
    todo = [j for j in jobs if j.name not in skipped]
    total = len(jobs)
    events(f"{total} shaders under {directory}: {len(skipped)} up to date, {len(todo)} to tune "
           f"{placement.describe()}")
    tuned: list[str] = []
    failed: dict[str, str] = {}
    for index, outcome in run_jobs(tune_job, todo, placement):
        job = todo[index]
        done = len(skipped) + len(tuned) + len(failed) + 1
        if isinstance(outcome, WorkerLost) or not outcome.ok:
            failed[job.name] = str(outcome) if isinstance(outcome, WorkerLost) else outcome.error
            manifest.pop(job.name, None)
            events(f"[{done}/{total}] {job.name}: FAILED: {failed[job.name]}")
        else:
            manifest[job.name] = _record(out_dir, job, outcome)
            tuned.append(job.name)
            events(f"[{done}/{total}] {job.name}: {outcome.summary} ({outcome.seconds:.1f} s)")
        _write_manifest(out_dir, manifest)  # after each shader: an interrupt keeps what is done
        if failed.get(job.name) == "interrupted":
            raise KeyboardInterrupt  # the rest would be interrupted too; the CLI exits 130
    order = {j.name: i for i, j in enumerate(jobs)}
    return BatchResult(tuple(sorted(tuned, key=order.__getitem__)), skipped,
                       dict(sorted(failed.items(), key=lambda kv: order[kv[0]])),
                       time.monotonic() - start)


def _record(out_dir: Path, job: TuneJob, outcome: TuneOutcome) -> dict[str, str]:
    """Write a tuned shader's GLSL and log; its manifest entry."""
    glsl, log = output_paths(out_dir, job.name)
    glsl.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(glsl, outcome.glsl, inputs=[job.path])
    write_atomic(log, outcome.log, inputs=[job.path])
    return {"key": options_key(job.source, job.options, job.entry),
            "output": _sha256(outcome.glsl)}
