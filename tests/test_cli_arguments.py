"""The CLI's shared arguments: each defined once, with its default and its help read from
`bandlimit.defaults` (the value the library uses); and the two ways to start the command."""

from __future__ import annotations

import argparse
import subprocess
import sys

import pytest

from bandlimit import __version__, defaults
from bandlimit.cli import build_parser


def subcommands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


def option(command: str, flag: str) -> argparse.Action:
    return next(a for a in subcommands()[command]._actions if flag in a.option_strings)


SHARED = [
    ("render", "--res", defaults.RESOLUTION), ("eval", "--res", defaults.RESOLUTION),
    ("tune", "--res", defaults.RESOLUTION), ("view", "--res", defaults.RESOLUTION),
    ("eval", "--gt-spp", defaults.GROUND_TRUTH_SPP), ("tune", "--gt-spp", defaults.GROUND_TRUTH_SPP),
    ("eval", "--frames", defaults.TIMING_FRAMES), ("view", "--spp", defaults.BASELINE_SPP),
    ("compile", "--sigma", defaults.SIGMA), ("render", "--sigma", defaults.SIGMA),
    ("render", "--seed", defaults.GROUND_TRUTH_SEED),
    ("tune", "--population", defaults.POPULATION), ("tune", "--generations", defaults.GENERATIONS),
    ("tune", "--restarts", defaults.RESTARTS), ("tune", "--simplex-restarts", defaults.SIMPLEX_RESTARTS),
]


@pytest.mark.parametrize("command, flag, value", SHARED)
def test_defaults_and_their_help_come_from_the_defaults_module(command: str, flag: str, value: object) -> None:
    action = option(command, flag)
    assert action.default == value
    assert action.help is not None and f"default {value:g}" in action.help  # type: ignore[str-format]


def test_changing_a_default_changes_every_command(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(defaults, "RESOLUTION", 123)
    for command in ("render", "eval", "tune", "view"):
        assert option(command, "--res").default == 123


def test_target_choices_are_the_back_ends() -> None:
    from typing import get_args

    from bandlimit.back.glsl import Target
    from bandlimit.back.targets import TRANSLATED

    for command in ("check", "compile", "tune"):
        action = option(command, "--target")
        beyond = TRANSLATED if command == "compile" else ()  # through SPIR-V: compile only
        assert tuple(action.choices or ()) == get_args(Target) + beyond
        assert action.default == "glsl330"


def test_every_command_is_registered_once() -> None:
    assert list(subcommands()) == ["check", "compile", "cost", "render", "eval", "tune", "report", "view",
                                   "bench"]


@pytest.mark.parametrize("start", [["-m", "bandlimit.cli"], ["-c", "from bandlimit.cli import main; main()"]])
def test_the_module_and_the_console_entry_start_the_same_command(start: list[str]) -> None:
    done = subprocess.run([sys.executable, *start, "--version"], capture_output=True, text=True, timeout=60)
    assert (done.returncode, done.stdout.strip()) == (0, f"bandlimit {__version__}")
