"""The rewrite pass on hand-built IR: sites, switches and what the output DAG contains."""

from __future__ import annotations

import bandlimit.ir as ir
from bandlimit.ir.node import topological
from bandlimit.rewrite.bandlimit import (
    RewriteOptions, Switches, UniformSwitches, band_limit, find_sites,
)


def _checker2() -> tuple[ir.Node, ir.Node]:
    p = ir.input_("p", ir.VEC2)
    s, t = ir.swizzle(p, (0,)), ir.swizzle(p, (1,))
    ss = ir.call("step", [ir.call("fract", [s]), ir.fconst(0.5)])
    tt = ir.call("step", [ir.call("fract", [t]), ir.fconst(0.5)])
    one = ir.fconst(1.0)
    value = ir.add(ir.mul(ss, tt), ir.mul(ir.sub(one, ss), ir.sub(one, tt)))
    return p, ir.construct(ir.VEC3, [value])


def _helpers(root: ir.Node) -> set[str]:
    return {n.attr for n in topological(root) if n.op == "helper"}


def test_sites_of_listing2_in_genome_order() -> None:
    p, root = _checker2()
    sites = find_sites(root, p, RewriteOptions())
    assert [s.rule for s in sites] == ["fract", "step", "fract", "step", "product", "product"]
    paper = find_sites(root, p, RewriteOptions(footprint="paper"))
    assert [s.rule for s in paper] == ["fract", "step", "fract", "step"]


def test_no_site_chosen_is_the_original_dag() -> None:
    p, root = _checker2()
    out = band_limit(root, p, RewriteOptions(), Switches(()))
    assert out.result is root and not out.helpers


def test_patterns_replace_step_of_fract_when_both_sites_are_chosen() -> None:
    p, root = _checker2()
    all_sites = band_limit(root, p, RewriteOptions(), Switches(range(6)))
    # value and covariance slope of each pulse train from one fused call (rewrite/fusion.py)
    assert all_sites.helpers == {"bl_pulsetrain_vd"}
    only_steps = band_limit(root, p, RewriteOptions(), Switches([1, 3]))
    # the step over an unreplaced fract takes its width from fract's variance (moments.py)
    assert only_steps.helpers == {"bl_step", "bl_fract_moments"}
    assert band_limit(root, p, RewriteOptions(moments=False), Switches([1, 3])).helpers == {"bl_step"}
    naive = band_limit(root, p, RewriteOptions(patterns=False, covariance=False, moments=False),
                       Switches(range(4)))
    assert naive.helpers == {"bl_step", "bl_fract"}
    ir.verify(all_sites.result)


def test_search_variant_reads_every_switch_from_uniforms() -> None:
    p, root = _checker2()
    out = band_limit(root, p, RewriteOptions(), UniformSwitches(6))
    names = {n.attr for n in topological(out.result) if n.op == "uniform"}
    assert names == {"bl_site_on", "bl_site_coef"}
    assert {"bl_pulsetrain_vd", "bl_step_vd", "bl_fract_vd"} <= _helpers(out.result)
    ir.verify(out.result)


def test_checker_pattern_of_summed_floors() -> None:
    p = ir.input_("p", ir.VEC2)
    s, t = ir.swizzle(p, (0,)), ir.swizzle(p, (1,))
    checker = ir.call("mod", [ir.add(ir.call("floor", [s]), ir.call("floor", [t])), ir.fconst(2.0)])
    sites = find_sites(checker, p, RewriteOptions())
    assert [x.rule for x in sites] == ["floor", "floor", "mod"]
    out = band_limit(checker, p, RewriteOptions(), Switches(range(3)))
    assert out.helpers == {"bl_pulsetrain_vd"}
    only_mod = band_limit(checker, p, RewriteOptions(), Switches([2]))
    assert only_mod.helpers == {"bl_mod"}
    searched = band_limit(checker, p, RewriteOptions(), UniformSwitches(3))
    assert {"bl_pulsetrain_vd", "bl_mod", "bl_floor"} <= _helpers(searched.result)
