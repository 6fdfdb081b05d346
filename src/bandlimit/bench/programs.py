"""Random shaders for differential testing: a seeded generator over the front end's language.

`random_program(seed)` is pure (it imports nothing of the compiler) and deterministic on every
machine (`random.Random` is stable across Python versions). A program is a tree of `Node`s,
which the reducer (`bench/fuzzing.py`) edits, drawn from what real authors write: built-ins
with band-limiting rules (`RULE_CALLS`) and without (`OTHER_CALLS`), float/vec2/vec3
arithmetic, swizzles, constructors, `if/else`, `?:`, constant-bound loops, user functions with
`in`/`out` parameters, `const` values and `iTime`; entry `vec3 shade(vec2 p)`, or in about one
program of eight a Shadertoy `mainImage`. Arguments that could leave a function's domain are
guarded as authors guard them (`sqrt(abs(x))`, `x / (1.0 + abs(y))`, `pow(abs(x), 3.0)`,
`exp(clamp(x, -3.0, 3.0))`), so almost every original is finite on the plane; the harness still
checks, and skips a seed whose original is not."""

from __future__ import annotations

import random
import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

from bandlimit.bench.program_tree import (
    Node,
    binary,
    call,
    float_text,
    leaf,
    literal,
    program_text,
)

# the tree's names the reducer and the tests take from here, beside the generator's own
__all__ = ["RULE_CALLS", "OTHER_CALLS", "Node", "literal", "program_text", "random_program",
           "random_tree"]

MAX_DEPTH = 3
_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
# every construct the generator can emit: the coverage test looks for each one's spelling
RULE_CALLS = ("floor", "fract", "ceil", "trunc", "round", "mod", "abs", "sign", "step",
              "smoothstep", "clamp", "min", "max", "sin", "cos", "exp", "pow", "mix")
OTHER_CALLS = ("length", "dot", "distance", "atan", "sqrt", "normalize", "log", "inversesqrt",
               "tanh", "exp2", "asin", "cross")


# ---- generation ----------------------------------------------------------------------------

NICE = (0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 8.0, 10.0)
SCALES = (0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 10.0)
SWIZZLES = {("vec2", "float"): ("x", "y"), ("vec3", "float"): ("x", "y", "z"),
            ("vec2", "vec2"): ("yx", "xx", "yy"), ("vec3", "vec2"): ("xy", "zx", "yz"),
            ("vec3", "vec3"): ("zyx", "yzx", "xxy"), ("vec2", "vec3"): ("xyx", "yxy")}


@dataclass(frozen=True)
class Signature:
    name: str
    params: tuple[tuple[str, str], ...]  # (qualifier, type); "out" parameters are results
    result: str


class _Generator:
    """Draws one program; `scope` lists the variables an expression may read."""

    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)
        self.scope: list[tuple[str, str]] = []
        self.functions: list[Signature] = []
        self.uses_time = False
        self.counter = 0
        self.loop_vars: list[str] = []
        self.varying: set[str] = set()
        self.coord: str | None = "p"  # the vec2 position in scope (None: a float-only function)

    def fresh(self, stem: str) -> str:
        self.counter += 1
        return f"{stem}{self.counter}"

    def chance(self, p: float) -> bool:
        return self.rng.random() < p

    def lit(self) -> Node:
        nice = self.chance(0.6)
        return literal("float",
                       self.rng.choice(NICE) if nice else round(self.rng.uniform(-2.0, 4.0), 2))

    def leaf(self, type_: str) -> Node:
        names = [n for n, t in self.scope if t == type_]
        names = [n for n in names if n in self.varying] or names
        if names and self.chance(0.6):
            return leaf(type_, self.rng.choice(names))
        if type_ == "float":
            return self._float_leaf()
        if type_ == "vec2":
            base = (leaf("vec2", self.coord) if self.coord
                    else call("vec2", "vec2", self._float_leaf()))
            return base if self.chance(0.4) else binary("*", "vec2", base,
                                                        literal("float", self.rng.choice(SCALES)))
        if type_ == "vec3":
            return call("vec3", "vec3", self.leaf("float"))
        raise ValueError(type_)

    def _float_leaf(self) -> Node:
        r = self.rng.random()
        if r < 0.45:
            return leaf("float", f"{self.coord}.{self.rng.choice('xy')}" if self.coord else "x")
        if r < 0.55 and self.loop_vars:
            return call("float", "float", leaf("int", self.loop_vars[-1]))
        if r < 0.62:
            self.uses_time = True
            return leaf("float", "iTime")
        vectors = [(n, t) for n, t in self.scope if t in ("vec2", "vec3")]
        if r < 0.8 and vectors:
            name, t = self.rng.choice(vectors)
            return Node("swz", "float", self.rng.choice(SWIZZLES[(t, "float")]), (leaf(t, name),))
        return self.lit()

    # -- expressions
    def expr(self, type_: str, depth: int = 0) -> Node:
        if depth >= MAX_DEPTH or (depth > 0 and self.chance(0.25)):
            return self.leaf(type_)
        make = {"float": self._float, "vec2": self._vec2, "vec3": self._vec3}[type_]
        return make(depth + 1)

    def _float(self, d: int) -> Node:
        f = partial(self.expr, "float", d)  # a sub-expression one level down
        choices: list[tuple[float, Callable[[], Node]]] = [
            (3, lambda: binary(self.rng.choice("+-*"), "float", f(), f())),
            (2, lambda: binary("*", "float", f(), self.lit())),
            (1,
             lambda: binary("/", "float", f(),
                            binary("+", "float", literal("float", 1.0),
                                   call("abs", "float", f())))),
            (1, lambda: Node("neg", "float", "", (f(),))),
            (6,
             lambda: call(self.rng.choice(("floor", "fract", "ceil", "trunc", "round", "abs",
                                           "sign", "sin", "cos")), "float", f())),
            (1,
             lambda: call("exp", "float",
                          call("clamp", "float", f(), literal("float", -3.0),
                               literal("float", 3.0)))),
            (2,
             lambda: call("mod", "float", f(),
                          self.lit() if self.chance(0.7)
                          else binary("+", "float", literal("float", 1.0),
                                      call("abs", "float", f())))),
            (2, lambda: call("step", "float", f(), f())),
            (2, self._smoothstep),
            (1, lambda: call("clamp", "float", f(), *self._bounds())),
            (2,
             lambda: call(self.rng.choice(("min", "max")), "float", f(),
                          f() if self.chance(0.5) else self.lit())),
            (1,
             lambda: call("pow", "float", call(self.rng.choice(("abs", "fract")), "float", f()),
                          literal("float", self.rng.choice((2.0, 3.0, 4.0))))),
            (2,
             lambda: call("mix", "float", f(), f(), self.lit_unit() if self.chance(0.5) else f())),
            (2, lambda: self._geometric(d)),
            (2, lambda: self._other_call(d)),
            (1, lambda: self._hash(d)),
            (1, lambda: Node("sel", "float", "", (self.cond(d), f(), f()))),
            (1, lambda: Node("swz", "float", self.rng.choice(("x", "y")), (self.expr("vec2", d),))),
        ]
        choices += [(2, partial(self.call_user, sig, d)) for sig in self.functions if sig.result
                    == "float"]
        return self._pick(choices)

    def _pick(self, choices: list[tuple[float, Callable[[], Node]]]) -> Node:
        return self.rng.choices([m for _, m in choices], weights=[w for w, _ in choices])[0]()

    def lit_unit(self) -> Node:  # a constant mix weight
        return literal("float", self.rng.choice((0.1, 0.25, 0.5, 0.75, 0.9)))

    def _bounds(self) -> tuple[Node, Node]:
        lo = self.rng.choice((-1.0, 0.0, 0.0, 0.25, 0.5))
        return literal("float", lo), literal("float", lo + self.rng.choice((0.5, 1.0, 2.0)))

    def _smoothstep(self) -> Node:
        lo, hi = self._bounds()
        return call("smoothstep", "float", lo, hi, self.expr("float", MAX_DEPTH - 1))

    def _geometric(self, d: int) -> Node:
        t = self.rng.choice(("vec2", "vec2", "vec3"))
        v = partial(self.expr, t, d)
        name = self.rng.choice(("length", "dot", "distance"))
        return call(name, "float", v()) if name == "length" else call(name, "float", v(), v())

    def _other_call(self, d: int) -> Node:
        """A built-in without a rule, its argument guarded into its domain."""
        x = self.expr("float", d)
        one, n = literal("float", 1.0), partial(literal, "float")
        guarded = {
            "atan": lambda: call("atan", "float", x, self.expr("float", d)),
            "sqrt": lambda: call("sqrt", "float", call("abs", "float", x)),
            "log": lambda: call("log", "float", binary("+", "float", one, call("abs", "float", x))),
            "inversesqrt": lambda: call("inversesqrt", "float",
                                        binary("+", "float", one, call("abs", "float", x))),
            "exp2": lambda: call("exp2", "float", call("clamp", "float", x, n(-4.0), n(4.0))),
            "asin": lambda: call("asin", "float", call("clamp", "float", x, n(-1.0), one)),
            "tanh": lambda: call("tanh", "float", x),
        }
        return guarded[self.rng.choice(sorted(guarded))]()

    def _hash(self, d: int) -> Node:
        """The random-per-cell idiom `fract(sin(dot(floor(q), k)) * 43758.5453)`."""
        cell = call("floor", "vec2", self.expr("vec2", d))
        k = leaf("vec2", "vec2(12.9898, 78.233)")
        return call("fract", "float",
                    binary("*", "float", call("sin", "float", call("dot", "float", cell, k)),
                                             leaf("float", "43758.5453")))

    def cond(self, d: int) -> Node:
        c = Node("cmp", "bool", self.rng.choice(("<", ">", "<=", ">=")),
                 (self.expr("float", d), self.expr("float", d) if self.chance(0.5) else self.lit()))
        if self.chance(0.15):
            other = Node("cmp", "bool", "<", (self.expr("float", MAX_DEPTH), self.lit()))
            return Node("logic", "bool", self.rng.choice(("&&", "||")), (c, other))
        return c

    def _vec2(self, d: int) -> Node:
        v = partial(self.expr, "vec2", d)
        f = partial(self.expr, "float", d)
        return self._pick([
            (2, lambda: call("vec2", "vec2", f(), f())),
            (3, lambda: binary(self.rng.choice("+-*"), "vec2", v(), v())),
            (2, lambda: binary("*", "vec2", v(), f() if self.chance(0.4) else self.lit())),
            (3,
             lambda: call(self.rng.choice(("floor", "fract", "abs", "sin", "cos", "sign")), "vec2",
                          v())),
            (1, lambda: call("mod", "vec2", v(), self.lit())),
            (1, lambda: self._rotate(v())),
            (1, lambda: Node("swz", "vec2", self.rng.choice(SWIZZLES[("vec2", "vec2")]), (v(),))),
            (1,
             lambda: Node("swz", "vec2", self.rng.choice(SWIZZLES[("vec3", "vec2")]),
                          (self.expr("vec3", d),))),
            (1,
             lambda: call("mix", "vec2", v(), v(), self.lit_unit() if self.chance(0.5) else f())),
            (1, lambda: call(self.rng.choice(("min", "max")), "vec2", v(), v())),
            (1, lambda: call("clamp", "vec2", v(), *self._bounds())),
            (1, lambda: call("step", "vec2", call("vec2", "vec2", self.lit_unit()), v())),
            (1,
             lambda: call("normalize", "vec2",
                          binary("+", "vec2", v(), leaf("vec2", "vec2(0.37, 0.71)")))),
        ])

    def _rotate(self, v: Node) -> Node:
        a = float_text(self.rng.choice((0.3, 0.5, 0.785, 1.1, 2.0)))
        return binary("*", "vec2", leaf("mat2", f"mat2(cos({a}), -sin({a}), sin({a}), cos({a}))"),
                      v)

    def _vec3(self, d: int) -> Node:
        v = partial(self.expr, "vec3", d)
        f = partial(self.expr, "float", d)
        return self._pick([
            (2, lambda: call("vec3", "vec3", f())),
            (2, lambda: call("vec3", "vec3", f(), f(), f())),
            (2, lambda: call("vec3", "vec3", self.expr("vec2", d), f())),
            (2, lambda: binary(self.rng.choice("+-*"), "vec3", v(), v())),
            (1, lambda: binary("*", "vec3", v(), f())),
            (2, lambda: call(self.rng.choice(("abs", "fract", "floor", "sin")), "vec3", v())),
            (1, lambda: self._palette(f())),
            (2,
             lambda: call("mix", "vec3", v(), v(), f() if self.chance(0.5) else self.lit_unit())),
            (1, lambda: call("clamp", "vec3", v(), literal("float", 0.0), literal("float", 1.0))),
            (1, lambda: Node("swz", "vec3", self.rng.choice(SWIZZLES[("vec3", "vec3")]), (v(),))),
            (1,
             lambda: Node("swz", "vec3", self.rng.choice(SWIZZLES[("vec2", "vec3")]),
                          (self.expr("vec2", d),))),
            (1, lambda: call("cross", "vec3", v(), leaf("vec3", "vec3(0.0, 0.0, 1.0)"))),
        ])

    def _palette(self, t: Node) -> Node:
        """Quilez's cosine palette `0.5 + 0.5 * cos(6.28318 * (t + phase))`."""
        phase = leaf("vec3", "vec3(0.0, 0.33, 0.67)")
        arg = binary("*", "vec3", leaf("float", "6.28318"), binary("+", "vec3", t, phase))
        return binary("+", "vec3", leaf("float", "0.5"),
                      binary("*", "vec3", leaf("float", "0.5"), call("cos", "vec3", arg)))

    def call_user(self, sig: Signature, d: int) -> Node:
        return call(sig.name, sig.result,
                    *(self.expr(t, max(d, MAX_DEPTH - 1)) for _, t in sig.params))

    # -- statements
    def declare(self, type_: str, stem: str) -> Node:
        init = self.expr(type_)
        for _ in range(3):  # mostly values that vary over the plane: constants make flat images
            if self.varies(init) or self.chance(0.2):
                break
            init = self.expr(type_)
        node = Node("decl", type_, self.fresh(stem), (init,))
        self.scope.append((node.text, type_))
        self.mark(node.text, init)
        return node

    def varies(self, n: Node) -> bool:
        """Whether `n` reads the position (directly or through a varying variable)."""
        if n.kind == "leaf":
            return bool(set(_TOKEN.findall(n.text)) & (self.varying | {"p", "q", "x", "fragCoord"}))
        return any(self.varies(k) for k in n.kids)

    def mark(self, name: str, value: Node) -> None:
        if self.varies(value):
            self.varying.add(name)

    def statement(self) -> list[Node]:
        """One to three statements; may add variables to the scope."""
        locals_ = [(n, t) for n, t in self.scope if not n.startswith(("K", "k", "p"))]
        r = self.rng.random()
        if r < 0.4 or not locals_:
            t = self.rng.choice(("float", "float", "vec2", "vec3"))
            return [self.declare(t, {"float": "a", "vec2": "q", "vec3": "c"}[t])]
        if r < 0.5:
            node = Node("cdecl", "float", self.fresh("k"), (self.lit(),))
            self.scope.append((node.text, "float"))
            return [node]
        name, t = self.rng.choice(locals_)
        if r < 0.62:
            op = self.rng.choice(("=", "+=", "*=", "-="))
            rhs = self.expr("float" if op == "*=" and self.chance(0.5) else t)
            self.mark(name, rhs)
            return [Node("assign", t, f"{name} {op}", (rhs,))]
        if r < 0.77:
            branch = self._if(name, t)
            self.mark(name, branch)
            return [branch]
        if r < 0.9:
            return [self._loop()]
        outs = [s for s in self.functions if s.result == "void"]
        return self._out_call(outs[0]) if outs else [self.declare("float", "a")]

    def _if(self, name: str, t: str) -> Node:
        cond = self.cond(1)
        then = Node("block", kids=(Node("assign", t, f"{name} =", (self.expr(t, 1),)),))
        other = (Node("assign", t, f"{name} =", (self.expr(t, 1),)),) if self.chance(0.6) else ()
        if self.chance(0.3):  # a ?: that merges a value instead of a statement
            return Node("assign", t, f"{name} =",
                        (Node("sel", t, "", (cond, self.expr(t, 2), self.expr(t, 2))),))
        return Node("if", kids=(cond, then, Node("block", kids=other)))

    def _loop(self) -> Node:
        """A constant-bound loop summing terms (an fBm when it also scales its domain)."""
        acc, var = self.fresh("s"), self.fresh("i")
        octave = self.chance(0.4) and self.coord == "p"
        self.loop_vars.append(var)
        if octave:  # octave i reads the position at frequency 2^i, with weight 2^-i
            self.coord = f"(p * exp2(float({var})))"
        term = self.expr("float", 1)
        if octave:
            fade = call("exp2", "float", leaf("float", f"-float({var})"))
            term, self.coord = binary("*", "float", fade, term), "p"
        self.loop_vars.pop()
        count = leaf("int", str(self.rng.choice((2, 3, 4))))
        body = Node("block", kids=(Node("assign", "float", f"{acc} +=", (term,)),))
        self.scope.append((acc, "float"))
        self.mark(acc, term)
        init = Node("decl", "float", acc, (literal("float", 0.0),))
        return Node("block", kids=(init, Node("for", text=var, kids=(count, body))))

    def _out_call(self, sig: Signature) -> list[Node]:
        args: list[Node] = []
        decls: list[Node] = []
        for qual, t in sig.params:
            if qual == "out":
                name = self.fresh("r")
                decls.append(Node("declv", t, name))
                args.append(leaf(t, name))
            else:
                args.append(self.expr(t, 1))
        self.scope += [(d.text, d.type) for d in decls]
        statement = Node("expr", kids=(call(sig.name, "void", *args),))
        for d in decls:
            self.mark(d.text, statement)
        return [*decls, statement]

    def function(self, index: int) -> Node:
        """A user function: `float fN(float x, vec2 q)` or `void fN(in vec2 q, out float r…)`."""
        name = f"f{index}"
        saved, self.scope = self.scope, [(n, t) for n, t in self.scope if n.startswith("K")]
        if self.chance(0.5):
            params: tuple[tuple[str, str], ...] = (
                (("in", "float"), ("", "vec2")) if self.chance(0.5) else (("", "float"),))
            names = ("x", "q")[:len(params)]
            self.scope += [("x", "float"), ("q", "vec2")][:len(params)]
            self.coord = "q" if len(params) == 2 else None
            body = [self.declare("float", "a")] if self.chance(0.5) else []
            body.append(Node("return", kids=(self.expr("float"),)))
            sig = Signature(name, params, "float")
        else:
            outs = (("out", "float"), ("out", "vec3"))[:self.rng.choice((1, 2))]
            params = (("in", "vec2"), *outs)
            names = ("q", "r", "c")[:len(params)]
            self.scope.append(("q", "vec2"))
            self.coord = "q"
            body = [Node("assign", t, f"{n} =", (self.expr(t),))
                    for (_, t), n in zip(outs, names[1:])]
            sig = Signature(name, params, "void")
        self.scope, self.coord = saved, "p"
        text = ", ".join(f"{q} {t} {n}".strip() for (q, t), n in zip(params, names))
        self.functions.append(sig)
        return Node("func", sig.result, name, (leaf("", text), Node("block", kids=tuple(body))))

    def result(self) -> Node:
        """The colour: built from the most recent locals, so few statements are dead."""
        floats = [leaf("float", n) for n, t in self.scope
                  if t == "float" and n in self.varying][-3:]
        colours = [leaf("vec3", n) for n, t in self.scope if t == "vec3" and n in self.varying]
        if colours and self.chance(0.5):
            base = colours[-1]
            return binary("*", "vec3", base, floats[-1]) if floats else base
        parts = [self.display(x) for x in (floats + [self.expr("float", 1) for _ in range(3)])[:3]]
        return call("vec3", "vec3", *parts) if self.chance(0.7) else call("vec3", "vec3", parts[0])

    def display(self, x: Node) -> Node:
        """Map a value into [0, 1] as authors do before writing a colour (or leave it)."""
        half, one = literal("float", 0.5), literal("float", 1.0)
        maps = (lambda: call("fract", "float", x),
                lambda: binary("+", "float", half,
                               binary("*", "float", half, call("sin", "float", x))),
                lambda: call("clamp", "float", x, literal("float", 0.0), one),
                lambda: binary("/", "float", call("abs", "float", x),
                               binary("+", "float", one, call("abs", "float", x))))
        r = self.rng.random()
        return maps[int(r / 0.125)]() if r < 0.5 else x


def random_tree(seed: int, statements: int | None = None) -> Node:
    """The program tree of `random_program(seed)`."""
    g = _Generator(seed)
    tops: list[Node] = []
    for _ in range(g.rng.choice((0, 1, 1, 2))):
        t, name = g.rng.choice(("float", "vec2")), g.fresh("K")
        tops.append(Node("cdecl", t, name,
                         (g.lit() if t == "float" else call("vec2", "vec2", g.lit(), g.lit()),)))
        g.scope.append((name, t))
    tops += [g.function(i) for i in range(g.rng.choice((0, 1, 1, 2)))]
    shadertoy = g.chance(0.125)
    g.scope.append(("p", "vec2"))
    body: list[Node] = []
    if shadertoy:  # fragCoord is in pixels: scale it to the plane's units as authors do
        scale = literal("float", g.rng.choice((0.05, 0.1, 0.25)))
        body.append(Node("decl", "vec2", "p",
                         (binary("*", "vec2", leaf("vec2", "fragCoord"), scale),)))
    for _ in range(statements if statements is not None else g.rng.randint(2, 5)):
        body += g.statement()
    colour = g.result()
    if shadertoy:
        body.append(Node("assign", "vec4", "fragColor =",
                         (call("vec4", "vec4", colour, literal("float", 1.0)),)))
        entry = Node("func", "void", "mainImage",
                     (leaf("", "out vec4 fragColor, in vec2 fragCoord"),
                      Node("block", kids=tuple(body))))
    else:
        body.append(Node("return", kids=(colour,)))
        entry = Node("func", "vec3", "shade", (leaf("", "vec2 p"), Node("block", kids=tuple(body))))
    uniforms = [Node("uniform", "float", "iTime")] if g.uses_time else []
    return Node("program", kids=(*uniforms, *tops, entry))


def random_program(seed: int, statements: int | None = None) -> str:
    """A random, well-typed shader in `shade(vec2 p)` (or `mainImage`) form."""
    return program_text(random_tree(seed, statements))
