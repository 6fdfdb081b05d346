"""`Result.liveness` (`rewrite/liveness.py`) against what a second rewrite says.

The search used to learn which coefficients a genome's candidate reads by rewriting the program
again with the genome's bits as constants and every coefficient a uniform, then scanning the
output for `bl_site_coef[k]`. That rewrite is the oracle here: the walk over the one search
variant must give the same answer on every built-in shader, under every bench configuration,
for the all-, none- and random genomes.
"""

from __future__ import annotations

import random

import pytest

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.bench.configs import CONFIGS
from bandlimit.compiler import CompileOptions, Result, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.ir import Node, topological
from bandlimit.ir.program import Program
from bandlimit.rewrite.bandlimit import SITE_COEF, UniformSwitches, band_limit
from bandlimit.rewrite.normalize import normalize_program
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.shaders import ALIASES, builtin_names, builtin_path

SHADERS = [name for name in builtin_names() if name not in ALIASES]
Genome = tuple[bool, ...]


class _GenomeSwitches(UniformSwitches):
    """The oracle's switches: the genome's bits as constants, every coefficient a uniform."""

    def __init__(self, genome: Genome) -> None:
        super().__init__(len(genome))
        self.genome = genome

    def on(self, site: Site) -> Node:
        return ir.bconst(self.genome[site.index])


def _coefficient_reads(root: Node) -> frozenset[int]:
    """The old scan: every `bl_site_coef[k]` the DAG reads."""
    return frozenset(int(n.args[1].attr[0]) for n in topological(root)
                     if n.op == "index" and n.args[0].op == "uniform"
                     and n.args[0].attr == SITE_COEF and n.args[1].op == "const")


def _rewritten(program: Program, options: RewriteOptions, genome: Genome) -> Node:
    program = normalize_program(program, options)  # what compile_program rewrites
    return band_limit(program.result, program.input, options, _GenomeSwitches(genome),
                      calls=program.calls).result


def _genomes(n: int, seed: int) -> list[Genome]:
    rng = random.Random(seed)
    random_ones = [tuple(rng.random() < 0.5 for _ in range(n)) for _ in range(6)]
    return [(True,) * n, (False,) * n, *random_ones]


def _program(name: str) -> Program:
    path = builtin_path(name)
    assert path is not None
    return load_shader(path)


def _search_variant(program: Program, options: RewriteOptions) -> Result:
    return compile_program(program, CompileOptions(rewrite=options, search_variant=True,
                                                   as_shade=True))


@pytest.mark.parametrize("name", SHADERS)
def test_liveness_is_what_a_second_rewrite_says(name: str) -> None:
    program = _program(name)
    for config, options in CONFIGS.items():
        search = _search_variant(program, options)
        live = search.liveness
        n = len(search.sites)
        assert live.tunable == _coefficient_reads(search.rewritten.result), config
        for genome in _genomes(n, seed=n):
            oracle = _coefficient_reads(_rewritten(program, options, genome))
            assert live.coefficients(genome) == oracle, (config, genome)


def test_circles_fracts_are_replaced_but_dead_under_their_squares() -> None:
    """circles1: fract, square, fract, square, step. A replaced square is its exact moments,
    computed from the fract's argument, so the replaced fract under it is read by nothing."""
    program = _program("circles1")
    search = _search_variant(program, RewriteOptions())
    live = search.liveness
    assert [s.rule for s in search.sites] == ["fract", "square", "fract", "square", "step"]
    for genome, coefficients in (((True,) * 5, {4}), ((True, False, True, False, True), {0, 2, 4}),
                                 ((True, True, True, False, False), {2})):
        assert live.coefficients(genome) == coefficients == _coefficient_reads(
            _rewritten(program, RewriteOptions(), genome))


@pytest.mark.parametrize("name", ["circles1", "checker2", "brick", "noise1"])  # brick: 19 sites
def test_bits_outside_the_switches_read_do_not_change_the_output(name: str) -> None:
    program = _program(name)
    options = RewriteOptions()
    live = _search_variant(program, options).liveness
    n = len(live.slots)
    flipped_any = False
    for genome in _genomes(n, seed=1):
        root = _rewritten(program, options, genome)
        for i in set(range(n)) - live.switches(genome):
            other = genome[:i] + (not genome[i],) + genome[i + 1:]
            assert _rewritten(program, options, other) is root, (genome, i)  # hash-consed
            flipped_any = True
    # checker2's pulse patterns and noise1's octaves read every switch under every genome
    assert flipped_any == (name not in ("checker2", "noise1"))


def test_a_specialized_output_reads_no_slots() -> None:
    program = _program("checker2")
    specialized = compile_program(program, CompileOptions(sites="all", coefficients={0: 2.0}))
    assert specialized.liveness.slots == (None,) * len(specialized.sites)
    assert specialized.liveness.coefficients((True,) * len(specialized.sites)) == frozenset()


def test_a_genome_must_have_a_bit_per_site() -> None:
    live = _search_variant(_program("circles1"), RewriteOptions()).liveness
    with pytest.raises(ValueError, match="5 sites"):
        live.coefficients((True,) * 4)
