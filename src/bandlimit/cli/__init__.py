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
from bandlimit.cli.arguments import Subparsers
from bandlimit.cli.compiling import add_check, add_compile
from bandlimit.cli.costing import add_cost
from bandlimit.cli.measuring import add_eval, add_render, add_report, add_view_command
from bandlimit.cli.tuning import add_bench, add_tune
from bandlimit.diagnostics import BandlimitError, Diagnostic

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


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    out, err = Console(highlight=False), Console(stderr=True, highlight=False)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args, out))
    except BandlimitError as exc:
        for diag in exc.diagnostics:
            err.print(diag.render(), markup=False, highlight=False, soft_wrap=True)
        return 2
    except KeyboardInterrupt:
        err.print("interrupted")
        return 130
    except (OSError, MemoryError) as exc:
        err.print(Diagnostic(str(exc), path=getattr(exc, "filename", None)).render(), markup=False)
        return 2

