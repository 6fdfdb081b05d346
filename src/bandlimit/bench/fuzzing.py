"""Differential testing of `compile` on random programs: check one, and reduce a failure.

`check_static(source)` runs the front end, `compile` with defaults and `glslangValidator` on the
output (no rendering). `check_program(source)` adds renders on the plane scene at a tiny size —
the original at 1 sample per pixel, its Gaussian ground truth, the compiled output at 1 sample —
counts non-finite pixels explicitly (before any clamp) and compares L2 errors. A program *fails*
when the front end crashes, the output does not validate or has a non-finite pixel, or its L2
exceeds `bar` × the 1-spp L2 + `atol` (the absolute slack, a quarter of an 8-bit level, keeps a
constant image whose 1-spp error is 0 from failing on float rounding). An original that is
itself non-finite somewhere is not the compiler's fault: its stage is `original-nonfinite` and
the caller moves on to the next seed.

`reduce_program(tree, still_fails)` shrinks a generator tree (`bench/programs.py`) greedily
while the failure persists: delete a declaration or statement, keep one branch of an `if`, run
a loop once, replace an expression by a same-typed operand or by a constant.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field, replace
from typing import Any

from bandlimit.bench.programs import Node, literal, program_text

STAGES = ("ok", "rejected", "crash", "invalid", "original-nonfinite", "nonfinite", "worse")
FAILURES = ("rejected", "crash", "invalid", "nonfinite", "worse")


@dataclass(frozen=True)
class FuzzSettings:
    resolution: int = 16
    views: tuple[tuple[str, int], ...] = (("train", 0), ("train", 2), ("validation", 1))
    gt_spp: int = 1024
    uniforms: Mapping[str, float] = field(default_factory=lambda: {"iTime": 1.3})
    bar: float = 1.02
    atol: float = 1.0 / 1024.0


# A second configuration no verification view resembles: 32², three of the scene's validation
# views (yaws 19°, 163°, 307°, height 12); the defaults above are 16² on train 0, 2, validation 1.
UNSEEN = FuzzSettings(resolution=32,
                      views=(("validation", 0), ("validation", 2), ("validation", 4)))

@dataclass(frozen=True)
class ProgramCheck:
    stage: str  # one of STAGES
    message: str = ""
    sites: int = 0
    l2_1spp: float = math.nan
    l2_compiled: float = math.nan
    nonfinite_original: int = 0  # pixels with a NaN or Inf channel, over all views
    nonfinite_compiled: int = 0

    @property
    def failed(self) -> bool:
        return self.stage in FAILURES

    @property
    def ratio(self) -> float:
        """Compiled L2 over 1-spp L2 (inf when the 1-spp image is exact and the output is not)."""
        if not (math.isfinite(self.l2_compiled) and math.isfinite(self.l2_1spp)):
            return math.nan
        if self.l2_1spp == 0.0:
            return 1.0 if self.l2_compiled == 0.0 else math.inf
        return self.l2_compiled / self.l2_1spp

    def to_json(self) -> dict[str, Any]:
        def num(x: float) -> float | None:
            return x if math.isfinite(x) else None
        return {"stage": self.stage, "message": self.message, "sites": self.sites,
                "l2_1spp": num(self.l2_1spp), "l2_compiled": num(self.l2_compiled),
                "ratio": num(self.ratio), "nonfinite_original": self.nonfinite_original,
                "nonfinite_compiled": self.nonfinite_compiled}


@dataclass(frozen=True)
class Compiled:
    original: str  # the input re-emitted in `shade(vec2 p)` form (what the renderer draws)
    output: str  # default `compile` output, in the input's own entry form
    shade_output: str  # the same band-limited shader in `shade_bl` form
    sites: int


def complete_shader(glsl: str, kind: str, result_glsl: str = "vec3") -> str:
    """A compiled `shade_bl`/`mainImage` library completed into a fragment shader for glslang."""
    head = "" if "#version" in glsl else "#version 330\n"
    if kind == "main":
        return glsl
    if kind == "mainImage":
        main = "out vec4 fz_colour;\nvoid main() { mainImage(fz_colour, gl_FragCoord.xy); }\n"
    else:
        value = "shade_bl(gl_FragCoord.xy)"
        colour = {"float": f"vec4({value})", "vec3": f"vec4({value}, 1.0)"}.get(result_glsl, value)
        main = f"out vec4 fz_colour;\nvoid main() {{ fz_colour = {colour}; }}\n"
    return head + glsl + main


def compile_source(source: str, name: str = "fuzz.glsl", verify: bool = True
                   ) -> Compiled | ProgramCheck:
    """Front end and default compile (verified, as `bandlimit compile` writes it, unless
    `verify` is false: `--no-verify`, which renders nothing); a failing `ProgramCheck` where
    either fails."""
    from bandlimit.back.glsl import EmitOptions, emit_program
    from bandlimit.compiler import CompileOptions, compile_program
    from bandlimit.diagnostics import BandlimitError
    from bandlimit.front.glsl import parse_shader
    from bandlimit.rewrite.options import RewriteOptions
    from bandlimit.search.verify import VerifyOptions, verified_compile

    try:
        program = parse_shader(source, name)
    except BandlimitError as exc:
        return ProgramCheck("rejected", str(exc).splitlines()[0])
    try:
        # what `bandlimit compile` writes (with or without --no-verify)
        verified = verified_compile(program, verify=VerifyOptions() if verify else None)
        default = verified.result
        kept = tuple(s.index for s in default.sites if s.chosen)
        rewrite = RewriteOptions(sampled=verified.sampled_pass)  # the options it was made with
        shade = compile_program(program, CompileOptions(sites=kept, as_shade=True,
                                                        rewrite=rewrite))
        original = emit_program(program, EmitOptions(as_kind="shade"))
    except Exception as exc:  # noqa: BLE001 - any exception is the bug being looked for
        return ProgramCheck("crash", f"{type(exc).__name__}: {exc}")
    output = complete_shader(default.glsl, program.entry.kind, program.result.type.glsl)
    return Compiled(original, output, shade.glsl, len(default.sites))


def check_static(source: str, verify: bool = True) -> tuple[ProgramCheck, Compiled | None]:
    """Front end, compile (`verify`: the verified compile, which renders) and glslang on the
    output; stage `ok` when all pass."""
    from bandlimit.glslang import errors

    compiled = compile_source(source, verify=verify)
    if isinstance(compiled, ProgramCheck):
        return compiled, None
    bad = errors(compiled.output)
    if bad:
        where = f"line {bad[0].line}: {bad[0].text}"
        return ProgramCheck("invalid", where, compiled.sites), compiled
    return ProgramCheck("ok", sites=compiled.sites), compiled


def render_check(compiled: Compiled, settings: FuzzSettings = FuzzSettings()) -> ProgramCheck:
    """Render original (1 spp, ground truth) and output on the plane; compare L2 errors."""
    from bandlimit.render.metrics import nonfinite_pixels, score
    from bandlimit.render.sampling import Renderer, Sampling
    from bandlimit.render.scene import SCENE

    views = [SCENE.views(which)[i] for which, i in settings.views]  # type: ignore[arg-type]
    uniforms = dict(settings.uniforms)
    original = Renderer(compiled.original, settings.resolution, uniforms=uniforms)
    output = Renderer(compiled.shade_output, settings.resolution, uniforms=uniforms)
    one = [original.render(v) for v in views]
    truth = [original.render(v, Sampling("gaussian", settings.gt_spp, 1)) for v in views]
    mine = [output.render(v) for v in views]
    # every channel, alpha too: the harness is stricter than the metrics
    bad_in, bad_out = nonfinite_pixels(one + truth, 4), nonfinite_pixels(mine, 4)
    base = ProgramCheck("ok", sites=compiled.sites, nonfinite_original=bad_in,
                        nonfinite_compiled=bad_out)
    if bad_in:
        return replace(base, stage="original-nonfinite")
    l2_one = score(one, truth).l2
    if bad_out:
        return replace(base, stage="nonfinite", l2_1spp=l2_one,
                       message=f"{bad_out} non-finite output pixels")
    l2_out = score(mine, truth).l2
    worse = l2_out > settings.bar * l2_one + settings.atol
    return replace(base, stage="worse" if worse else "ok", l2_1spp=l2_one, l2_compiled=l2_out,
                   message=f"L2 {l2_out:.4f} vs 1 spp {l2_one:.4f}" if worse else "")


def check_program(source: str, settings: FuzzSettings = FuzzSettings(),
                  static: tuple[ProgramCheck, Compiled | None] | None = None) -> ProgramCheck:
    """The whole differential check of one program (static, then rendered); `static` is
    `check_static(source)` when the caller has it already."""
    first, compiled = static or check_static(source)
    if first.stage != "ok" or compiled is None:
        return first
    try:
        return render_check(compiled, settings)
    except Exception as exc:  # noqa: BLE001 - a GL compile error of valid output is a finding
        return ProgramCheck("crash", f"render: {type(exc).__name__}: {str(exc)[:300]}",
                            compiled.sites)


# ---- reduction -----------------------------------------------------------------------------

Path = tuple[int, ...]
EXPRESSIONS = ("leaf", "call", "bin", "cmp", "logic", "neg", "swz", "sel")


def size(n: Node) -> int:
    return 1 + sum(size(k) for k in n.kids)


def _walk(n: Node, path: Path = ()) -> Iterator[tuple[Path, Node]]:
    """Every node with its path, parents before children (big edits are tried first)."""
    yield path, n
    for i, k in enumerate(n.kids):
        yield from _walk(k, (*path, i))


def _replace(n: Node, path: Path, new: Node | None) -> Node:
    """`n` with the node at `path` replaced by `new`, or removed from its parent when None."""
    i, rest = path[0], path[1:]
    if rest:
        kids = (*n.kids[:i], _replace(n.kids[i], rest, new), *n.kids[i + 1:])
    else:
        kids = (*n.kids[:i], *(() if new is None else (new,)), *n.kids[i + 1:])
    return replace(n, kids=kids)


def _smaller_expressions(n: Node) -> Iterator[Node]:
    if n.type in ("float", "vec2", "vec3", "vec4", "bool"):
        for value in (0.0, 1.0, 0.5):
            yield literal(n.type, value)
    if n.kind != "leaf":
        yield from (k for k in n.kids if k.type == n.type and k.kind in EXPRESSIONS)


def _edits(tree: Node) -> Iterator[Node]:
    """Candidate reductions of `tree`, coarse ones first."""
    for path, n in _walk(tree):
        if not path:
            continue
        if _at(tree, path[:-1]).kind in ("program", "block"):  # a declaration or statement
            yield _replace(tree, path, None)
        if n.kind == "if":
            yield _replace(tree, path, n.kids[1])
            yield _replace(tree, path, n.kids[2])
        if n.kind == "for" and n.kids[0].text != "1":
            yield _replace(tree, path, replace(n, kids=(leaf_int(1), n.kids[1])))
        if n.kind in EXPRESSIONS and not (n.kind == "leaf" and _is_constant(n)):
            for smaller in _smaller_expressions(n):
                yield _replace(tree, path, smaller)


def _at(n: Node, path: Path) -> Node:
    for i in path:
        n = n.kids[i]
    return n


def leaf_int(value: int) -> Node:
    return Node("leaf", "int", str(value))


def _is_constant(n: Node) -> bool:
    return (n.text[:1].isdigit() or n.text[:1] == "-"
            or n.text.startswith(("vec", "mat", "true", "false")))


def reduce_program(tree: Node, still_fails: Callable[[str], bool], budget: int = 600) -> Node:
    """The smallest tree found whose text still fails, by greedy one-pass-at-a-time deletion.

    After an accepted edit the scan resumes at the same position in the new tree's edit list
    (the edits before it were already refused), so a pass costs about one predicate call per
    node; passes repeat until one accepts nothing or `budget` calls are spent."""
    seen: dict[str, bool] = {}

    def fails(candidate: Node) -> bool:
        text = program_text(candidate)
        if text not in seen:
            seen[text] = still_fails(text)
        return seen[text]

    changed = True
    while changed and len(seen) < budget:
        changed, position = False, 0
        while len(seen) < budget:
            edits = [e for e in _edits(tree) if size(e) < size(tree)]
            accepted = next((k for k in range(position, len(edits)) if fails(edits[k])), None)
            if accepted is None:
                break
            tree, position, changed = edits[accepted], accepted, True
    return tree


def excess(check: ProgramCheck, settings: FuzzSettings = FuzzSettings()) -> float:
    """How far the compiled L2 is above the bar (positive: worse)."""
    return check.l2_compiled - settings.bar * check.l2_1spp - settings.atol


def same_failure(found: ProgramCheck,
                 settings: FuzzSettings = FuzzSettings()) -> Callable[[str], bool]:
    """The reducer's predicate: the program still fails as `found` did; a `worse` one by at
    least half its excess over the bar, so a reduction cannot drift to a borderline case."""
    def predicate(text: str) -> bool:
        check = check_program(text, settings)
        if check.stage != found.stage:
            return False
        return found.stage != "worse" or excess(check, settings) >= 0.5 * excess(found, settings)
    return predicate


def fuzz_seeds(count: int, first_seed: int = 0, settings: FuzzSettings = FuzzSettings(),
               render: bool = True) -> Iterator[tuple[int, ProgramCheck]]:
    """Check `count` programs from `first_seed` on. A seed whose original is non-finite is
    yielded (stage `original-nonfinite`) and replaced by the next seed; at most 2·count + 10
    seeds are tried, so a generator that only made such programs cannot loop forever."""
    from bandlimit.bench.programs import random_program

    checked = 0
    for seed in range(first_seed, first_seed + 2 * count + 10):
        if checked == count:
            return
        source = random_program(seed)
        result = check_program(source, settings) if render else check_static(source)[0]
        checked += result.stage != "original-nonfinite"
        yield seed, result


def called_names(tree: Node) -> list[str]:
    """The functions a (reduced) program calls, in first-use order: a regression file's name."""
    names: list[str] = []
    stack = [tree]
    while stack:
        n = stack.pop()
        constructor = n.text in ("vec2", "vec3", "vec4", "float")
        if n.kind == "call" and n.text not in names and not constructor:
            names.append(n.text)
        stack.extend(reversed(n.kids))
    return names


def regression_text(seed: int, check: ProgramCheck, reduced: ProgramCheck, source: str) -> str:
    """A reduced failing program with the header comment the regression corpus keeps."""
    def numbers(c: ProgramCheck) -> str:
        return (f"L2 compiled {c.l2_compiled:.4f}, 1 spp {c.l2_1spp:.4f}, ratio {c.ratio:.2f}, "
                f"non-finite output pixels {c.nonfinite_compiled}")
    lines = [f"// fuzz regression: random_program({seed}), reduced; fails with `{reduced.stage}`",
             f"// reduced:  {numbers(reduced)}"
             + (f"; {reduced.message}" if reduced.stage in ("rejected", "crash", "invalid")
                else ""),
             f"// original: {numbers(check)}",
             "// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 "
             "views, 1024 gt spp)"]
    return "\n".join(lines) + "\n" + source
