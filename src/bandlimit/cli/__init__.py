"""The `bandlimit` command: parse arguments, call one library function, print with rich.

One module per group of commands, each command an `add_*` function (its arguments) and a
`run_*` function: `compiling` (check, compile), `measuring` (render, eval, report, view),
`tuning` (tune, bench); `arguments` defines the arguments several commands share, once.
Adding an option to a command is an edit to its `add_*`/`run_*` pair alone.

Every command turns a `BandlimitError` into its rendered diagnostics on stderr and exit code 2;
no user error ends in a traceback.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence

from rich.console import Console

from bandlimit import __version__
from bandlimit.cli.arguments import Subparsers, plain_console
from bandlimit.cli.compiling import add_check, add_compile
from bandlimit.cli.costing import add_cost
from bandlimit.cli.measuring import add_eval, add_render, add_report, add_view_command
from bandlimit.cli.tuning import add_bench, add_tune
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.files import STDOUT

Command = Callable[[argparse.Namespace, Console], int]

# in the order `bandlimit --help` lists them
PARSERS: list[Callable[[Subparsers], None]] = [
    add_check, add_compile, add_cost, add_render, add_eval, add_tune, add_report, add_view_command,
    add_bench]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bandlimit", description="Antialias procedural GLSL shaders by band-limiting them.")
    parser.add_argument("--version", action="version", version=f"bandlimit {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in PARSERS:
        add(sub)
    return parser


def _writes_stdout(args: argparse.Namespace) -> bool:
    """Whether an output of the command is `-` (standard output): then what the command
    prints goes to stderr, so that stdout holds the output alone."""
    return STDOUT in (getattr(args, name, None) for name in ("output", "emit", "json"))


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    err = plain_console(stderr=True)
    out = err if _writes_stdout(args) else plain_console()
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return _run(args.func, args, out)
    except BandlimitError as exc:
        for diag in exc.diagnostics:
            err.print(diag.render(), soft_wrap=True)
        return 2
    except KeyboardInterrupt:
        err.print("interrupted")
        return 130
    except (OSError, MemoryError) as exc:
        err.print(Diagnostic(_os_message(exc), path=getattr(exc, "filename", None)).render())
        return 2


def _run(func: Command, args: argparse.Namespace, out: Console) -> int:
    import numpy as np

    # Constant folding and the measurements follow IEEE arithmetic (inf, NaN) as GLSL does;
    # numpy's floating-point warnings would only print internal file paths.
    with np.errstate(all="ignore"):
        return int(func(args, out))


def _os_message(exc: BaseException) -> str:
    strerror = getattr(exc, "strerror", None)
    return str(strerror) if strerror else str(exc) or type(exc).__name__
