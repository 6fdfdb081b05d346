"""The CLI fuzz target of issue 17: mutated shaders through `check` and `compile`.

Each case (`run_case(seed, ...)`) writes `cli_mutations.mutant(seed)` into a fresh input
directory and runs `bandlimit check IN`, `bandlimit compile IN -o OUT --no-verify` (with options
drawn from the seed) and, for one case in `verify_every`, the verified `compile IN -o OUT`.
Each invocation must hold to what the CLI promises (`judge`):

- the exit code is 0 or 2, and the run ends within the timeout (10 s);
- no traceback, and no Python warning with an internal path, on stderr;
- on exit 2, the first line of stderr (after `warning:` lines) is a diagnostic naming the
  input or the output, `PATH:LINE:COL: error: ...` or `PATH: error: ...`;
- the input file is unchanged (SHA-256 before and after), and no file appears beside it, in
  the output directory (apart from the output, on exit 0) or in the private TMPDIR;
- on exit 0, `check` prints `PATH: ok`; `compile`'s output exists and, wrapped as the renderer
  wraps it, validates with glslangValidator; `--json` prints one strict JSON object.

`minimise(data, still_fails)` shrinks a failing input greedily (lines, then chunks of
characters) while the same symptom persists. `cli_runner` runs the commands.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from bandlimit.bench.cli_mutations import Mutant, mutant
from bandlimit.bench.cli_runner import Outcome, Runner

TIMEOUT_S = 10.0
# options drawn for the unverified compile: each list one choice (the first most often)
COMPILE_OPTIONS: tuple[tuple[tuple[str, ...], ...], ...] = (
    ((), ("--target", "es300")),
    ((), ("--footprint", "paper")),
    ((), ("--fract", "box"), ("--fract", "tent"), ("--fract", "fourier")),
    ((), ("--sites", "none"), ("--sites", "0")),
    ((), ("--json",), ("--dump", "sites"), ("--dump", "bl-ir")),
)
_DIAGNOSTIC_TAIL = re.compile(r"(?::\d+:\d+)?: error: \S")
_INTERNAL = re.compile(r"\w+Warning: |File \"[^\"]+\.py\"|\.py:\d+: ")


@dataclass(frozen=True)
class Invocation:
    command: str  # "check", "compile" (--no-verify) or "compile-verified"
    options: tuple[str, ...] = ()  # besides the input and -o OUT

    def argv(self, shader: Path, output: Path | None) -> list[str]:
        name = "compile" if self.command.startswith("compile") else "check"
        out = ["-o", str(output)] if output is not None else []
        return [name, str(shader), *out, *self.options]

    @property
    def writes(self) -> bool:
        return self.command != "check"

    def describe(self) -> str:
        return " ".join([self.command, *self.options])


@dataclass(frozen=True)
class Failure:
    seed: int
    invocation: Invocation
    symptom: str  # the class: "traceback", "hang", "exit code", "diagnostic", ...
    detail: str  # what distinguishes one failure of a class from another (exception, message)
    stderr: str = ""

    @property
    def key(self) -> tuple[str, str, str]:
        return self.invocation.command, self.symptom, self.detail

    def describe(self) -> str:
        return f"{self.invocation.describe()}: {self.symptom}: {self.detail}"


@dataclass(frozen=True)
class CaseResult:
    mutant: Mutant
    failures: tuple[Failure, ...]
    outcomes: tuple[tuple[Invocation, Outcome], ...] = field(default=(), repr=False)

    @property
    def seconds(self) -> float:
        return sum(o.seconds for _, o in self.outcomes)


def plan(seed: int, verify_every: int) -> list[Invocation]:
    """The invocations of case `seed`: check, the unverified compile, sometimes verified."""
    rng = random.Random(f"cli-options-{seed}")
    options: list[str] = []
    for choices in COMPILE_OPTIONS:
        if rng.random() < 0.25:
            options += rng.choice(choices)
    out = [Invocation("check"), Invocation("compile", ("--no-verify", *options))]
    if verify_every > 0 and seed % verify_every == 0:
        out.append(Invocation("compile-verified"))
    return out


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else "missing"


def files_under(folder: Path) -> list[Path]:
    return sorted(p for p in folder.rglob("*") if not p.is_dir()) if folder.exists() else []


def traceback_detail(stderr: str) -> str:
    """`ExcType at module.py:LINE` of the innermost frame of the last traceback."""
    frames = re.findall(r'File "([^"]+)", line (\d+)', stderr)
    last = [line for line in stderr.strip().splitlines() if line and not line.startswith(" ")]
    exc = last[-1].split(":")[0] if last else "?"
    where = f" at {Path(frames[-1][0]).name}:{frames[-1][1]}" if frames else ""
    return exc + where


def _first_message(stderr: str) -> str:
    lines = [line for line in stderr.splitlines() if line.strip()
             and not line.startswith("warning: ")]
    return lines[0] if lines else ""


def _shape(message: str, paths: Sequence[str]) -> str:
    """A diagnostic with its paths and numbers blanked: the same class for every input."""
    for p in sorted(paths, key=len, reverse=True):
        message = message.replace(p, "PATH")
    return re.sub(r"\d+", "N", message)[:120]


def _diagnostic_detail(first: str, paths: Sequence[str]) -> str:
    """What a wrong first line names (one class per place named, whatever the message)."""
    if not first:
        return "(no message)"
    where, sep, _ = first.partition(": error: ")
    return f"names {_shape(where, paths)!r}" if sep else _shape(first, paths)


def judge_stderr(outcome: Outcome, paths: Sequence[str], named: Sequence[str] = (),
                 blank: Sequence[str] = ()) -> list[tuple[str, str]]:
    """(symptom, detail) of what is wrong with the exit code and stderr of one run; a
    diagnostic may name one of `paths` or of `named` (the options: `--sites: error: ...`).
    Details show `paths` and `blank` (the case directory) as PATH."""
    shown = [*paths, *blank]
    if outcome.timed_out:
        return [("hang", f"over {TIMEOUT_S:g} s of CPU time")]
    if outcome.rc < 0:
        return [("crash", f"killed by signal {-outcome.rc}")]
    found = []
    if "Traceback" in outcome.stderr:
        found.append(("traceback", traceback_detail(outcome.stderr)))
    elif outcome.rc not in (0, 2):
        message = _shape(_first_message(outcome.stderr), shown)
        found.append(("exit code", f"{outcome.rc}: {message}"))
    if _INTERNAL.search(outcome.stderr) and "Traceback" not in outcome.stderr:
        line = next(x for x in outcome.stderr.splitlines() if _INTERNAL.search(x))
        found.append(("internal warning", _shape(line, shown)))
    if outcome.rc == 2:
        first = _first_message(outcome.stderr)
        if not any(first.startswith(p) and _DIAGNOSTIC_TAIL.match(first, len(p))
                   for p in [*paths, *named]):
            found.append(("diagnostic", _diagnostic_detail(first, shown)))
    return found


def validate_output(text: str) -> str:
    """'' when compiled output `text`, wrapped as the renderer draws it, validates; else why."""
    from bandlimit.glslang import errors
    from bandlimit.render.wrapper import fragment_program

    main = "void main() { blr_color = vec4(blr_eval(gl_FragCoord.xy), 1.0); }\n"
    bad = errors(fragment_program(text, main))
    return f"line {bad[0].line}: {bad[0].text}" if bad else ""


def judge_success(inv: Invocation, outcome: Outcome, shader: Path, output: Path) -> list[str]:
    """What is wrong with a run that exited 0."""
    if not inv.writes:
        ok = outcome.stdout.startswith(f"{shader}: ok")
        return [] if ok else [f"stdout does not start with 'PATH: ok': {outcome.stdout[:60]!r}"]
    if not output.is_file():
        return ["exit 0 but no output file"]
    problems = []
    if "--json" in inv.options:
        try:
            json.loads(outcome.stdout, parse_constant=_no_constant)
        except ValueError as exc:
            problems.append(f"--json output is not strict JSON ({exc})")
    try:
        why = validate_output(output.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        why = "not UTF-8"
    if why:
        problems.append(f"output does not validate: {why}")
    return problems


def _no_constant(name: str) -> float:
    raise ValueError(f"bare {name}")


def judge_files(case: Path, shader: Path, before: str, output: Path, rc: int) -> list[str]:
    """What is wrong with the files after a run: the input changed, a stray file left."""
    problems = []
    if digest(shader) != before:
        problems.append("the input file changed")
    extra = [p for p in files_under(case / "in") if p != shader]
    extra += [p for p in files_under(case / "out") if not (rc == 0 and p == output)]
    extra += files_under(case / "tmp")
    if extra:
        names = sorted({re.sub(r"[\w-]{6,}", "X", p.name) for p in extra})
        problems.append(f"stray files left: {', '.join(names)}")
    return problems


def judge(seed: int, inv: Invocation, outcome: Outcome, case: Path, shader: Path,
          before: str, output: Path) -> list[Failure]:
    """Every broken promise of one run (see the module docstring)."""
    paths = [str(shader), str(output)]
    named = ["<arguments>", *(o for o in inv.options if o.startswith("--"))]
    found = judge_stderr(outcome, paths, named, [str(case)])
    if outcome.rc == 0 and not outcome.timed_out:
        found += [("wrong result", p) for p in judge_success(inv, outcome, shader, output)]
    found += [("files", p) for p in judge_files(case, shader, before, output, outcome.rc)]
    return [Failure(seed, inv, symptom, _shape(detail, [*paths, str(case)]), outcome.stderr[-2000:])
            for symptom, detail in found]


def reset(case: Path) -> None:
    """An empty case directory with in/, out/ and tmp/ (tmp/ is the runner's TMPDIR)."""
    for sub in ("in", "out", "tmp"):
        folder = case / sub
        if folder.exists():
            shutil.rmtree(folder)
        folder.mkdir(parents=True)


def run_invocation(runner: Runner, seed: int, inv: Invocation, data: bytes, name: str,
                   case: Path) -> tuple[Outcome, list[Failure]]:
    """Write the input afresh, run one invocation, judge it."""
    reset(case)
    shader = case / "in" / name
    shader.parent.mkdir(parents=True, exist_ok=True)
    shader.write_bytes(data)
    output = case / "out" / "out_bl.glsl"
    before = digest(shader)
    outcome = runner.run(inv.argv(shader, output if inv.writes else None), TIMEOUT_S)
    return outcome, judge(seed, inv, outcome, case, shader, before, output)


def run_case(seed: int, runner: Runner, case: Path, verify_every: int = 10) -> CaseResult:
    """Mutant `seed` through each invocation of `plan(seed)`."""
    m = mutant(seed)
    failures: list[Failure] = []
    outcomes = []
    for inv in plan(seed, verify_every):
        outcome, found = run_invocation(runner, seed, inv, m.data, m.name, case)
        outcomes.append((inv, outcome))
        failures += found
    return CaseResult(m, tuple(failures), tuple(outcomes))


def still_fails(runner: Runner, failure: Failure, name: str,
                case: Path) -> Callable[[bytes], bool]:
    """The predicate of `minimise`: the same invocation shows the same failure class."""
    def check(data: bytes) -> bool:
        _, found = run_invocation(runner, failure.seed, failure.invocation, data, name, case)
        return any(f.key == failure.key for f in found)
    return check


def _chunks(data: bytes, size: int) -> list[bytes]:
    return [data[i:i + size] for i in range(0, len(data), size)]


def minimise(data: bytes, fails: Callable[[bytes], bool], budget: int = 150) -> bytes:
    """Greedy delta debugging: drop lines, then ever smaller chunks, while `fails` holds;
    at most `budget` calls of `fails`."""
    calls = 0
    for unit in ("lines", 64, 16, 4, 1):
        parts = data.splitlines(keepends=True) if unit == "lines" else _chunks(data, int(unit))
        i = 0
        while i < len(parts) and calls < budget:
            trial = b"".join(parts[:i] + parts[i + 1:])
            calls += 1
            if trial and fails(trial):
                parts = parts[:i] + parts[i + 1:]
            else:
                i += 1
        data = b"".join(parts)
        if calls >= budget:
            break
    return data
