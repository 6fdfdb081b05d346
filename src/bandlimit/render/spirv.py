"""Weigh optimised SPIR-V: counted instructions on the heaviest path through each function.

The input is `spirv-dis --raw-id` text of a module that `render.cost` built and optimised.
`weigh(text)` returns three numbers for the entry point (docs/measurement.md, "Static cost"):

- `ops`: counted instructions on the heaviest path through the control-flow graph — the most
  over the successors of every branch, the sum along a sequence; a loop that is still a loop
  (one `spirv-opt --loop-unroll` could not unroll, such as one with a `break`) counts its
  heaviest iteration times its trip count, read from its induction variable;
- `transcendentals`: the most GLSL.std.450 transcendental instructions on any path, alike;
- `total`: every counted instruction in the function bodies, each once (static size).

Counted: every instruction in a function body except the free ones of `FREE` (labels,
structure, φ, returns, address arithmetic, debug lines) and the interface's own traffic:
loads from `Input` variables and stores through the wrapper's result variable (`sink`).
A loop whose trip count cannot be read counts one iteration and is reported in
`unbounded_loops`, so the figure is then a lower bound.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

# Instructions that cost nothing: structure and bookkeeping, not work. φ is a register move
# the SSA form implies; access chains fold into the load or store that uses them.
FREE = frozenset({
    "OpLabel", "OpFunction", "OpFunctionParameter", "OpFunctionEnd", "OpVariable", "OpPhi",
    "OpSelectionMerge", "OpLoopMerge", "OpBranch", "OpReturn", "OpReturnValue", "OpUnreachable",
    "OpKill", "OpLine", "OpNoLine", "OpNop", "OpUndef", "OpCopyObject", "OpAccessChain",
    "OpInBoundsAccessChain", "OpPtrAccessChain",
})
# GLSL.std.450's transcendental functions: what a GPU runs on its special-function unit
TRANSCENDENTAL = frozenset({
    "Exp", "Exp2", "Log", "Log2", "Pow", "Sqrt", "InverseSqrt", "Sin", "Cos", "Tan", "Asin",
    "Acos", "Atan", "Atan2", "Sinh", "Cosh", "Tanh", "Asinh", "Acosh", "Atanh",
})
_COMPARE: Mapping[str, Callable[[int, int], bool]] = {
    "OpSLessThan": operator.lt, "OpSLessThanEqual": operator.le, "OpSGreaterThan": operator.gt,
    "OpSGreaterThanEqual": operator.ge, "OpULessThan": operator.lt,
    "OpULessThanEqual": operator.le, "OpUGreaterThan": operator.gt,
    "OpUGreaterThanEqual": operator.ge, "OpINotEqual": operator.ne, "OpIEqual": operator.eq,
}
MAX_TRIPS = 1 << 20  # a trip count beyond this is read as unbounded


@dataclass(frozen=True, slots=True)
class Instruction:
    result: str | None  # "%12", or None
    op: str
    operands: tuple[str, ...]


@dataclass
class Block:
    label: str
    body: list[Instruction] = field(default_factory=list)
    successors: tuple[str, ...] = ()
    loop: tuple[str, str] | None = None  # (merge, continue) of a loop header


@dataclass(frozen=True)
class Weight:
    ops: int
    transcendentals: int
    total: int
    unbounded_loops: int


def parse(text: str) -> list[Instruction]:
    out = []
    for line in text.splitlines():
        tokens = line.split()
        if not tokens or tokens[0].startswith(";"):
            continue
        if len(tokens) > 2 and tokens[1] == "=":
            out.append(Instruction(tokens[0], tokens[2], tuple(tokens[3:])))
        else:
            out.append(Instruction(None, tokens[0], tuple(tokens[1:])))
    return out


@dataclass
class Module:
    """The parts of a module the weighing reads."""

    functions: dict[str, list[Block]]  # id -> blocks, entry block first
    entry: str
    names: dict[str, str]
    constants: dict[str, int]  # integer constants by id
    storage: dict[str, str]  # variable id -> storage class
    defs: dict[str, Instruction]  # result id -> defining instruction (in function bodies)


def _blocks(body: list[Instruction]) -> list[Block]:
    blocks: list[Block] = []
    for ins in body:
        if ins.op == "OpLabel":
            blocks.append(Block(str(ins.result)))
            continue
        if not blocks:
            continue  # OpFunctionParameter before the first label
        block = blocks[-1]
        block.body.append(ins)
        if ins.op == "OpLoopMerge":
            block.loop = (ins.operands[0], ins.operands[1])
        elif ins.op == "OpBranch":
            block.successors = (ins.operands[0],)
        elif ins.op == "OpBranchConditional":
            block.successors = ins.operands[1:3]
        elif ins.op == "OpSwitch":
            block.successors = (ins.operands[1], *ins.operands[3::2])
    return blocks


def module(text: str) -> Module:
    m = Module({}, "", {}, {}, {}, {})
    current: str | None = None
    body: list[Instruction] = []
    for ins in parse(text):
        if ins.op == "OpName":
            m.names[ins.operands[0]] = " ".join(ins.operands[1:]).strip('"')
        elif ins.op == "OpEntryPoint":
            m.entry = ins.operands[1]
        elif ins.op == "OpConstant" and ins.result and ins.operands[1].lstrip("-").isdigit():
            m.constants[ins.result] = int(ins.operands[1])
        elif ins.op == "OpVariable" and ins.result and current is None:
            m.storage[ins.result] = ins.operands[1]
        elif ins.op == "OpFunction":
            current, body = str(ins.result), []
        elif ins.op == "OpFunctionEnd" and current is not None:
            m.functions[current], current = _blocks(body), None
        elif current is not None:
            body.append(ins)
            if ins.result:
                m.defs[ins.result] = ins
    return m


def _root(m: Module, pointer: str) -> str:
    """The variable a pointer points into, through access chains."""
    while pointer in m.defs and m.defs[pointer].op.endswith("AccessChain"):
        pointer = m.defs[pointer].operands[1]
    return pointer


def counted(m: Module, ins: Instruction, sink: str | None) -> bool:
    """Whether `ins` counts: not free, and not the interface's own loads and stores."""
    if ins.op in FREE:
        return False
    if ins.op == "OpLoad":
        return m.storage.get(_root(m, ins.operands[1])) != "Input"
    if ins.op == "OpStore":
        return _root(m, ins.operands[0]) != sink
    return True


def transcendental(ins: Instruction) -> bool:
    return ins.op == "OpExtInst" and len(ins.operands) > 2 and ins.operands[2] in TRANSCENDENTAL


def _induction(m: Module, header: Block, var: str) -> tuple[int, int] | None:
    """(initial value, step) of `var` if it is an integer φ of `header` that starts at a constant
    and steps by a constant each iteration."""
    phi = m.defs.get(var)
    if phi is None or phi.op != "OpPhi" or phi not in header.body:
        return None
    values = phi.operands[1::2]
    inits = [m.constants[v] for v in values if v in m.constants]
    steps = [m.defs[v] for v in values if v in m.defs and m.defs[v].op in ("OpIAdd", "OpISub")]
    if len(inits) != 1 or len(steps) != 1 or len(values) != 2:
        return None
    a, b = steps[0].operands[1:3]
    other = b if a == var else a if b == var else None
    if other not in m.constants or (steps[0].op == "OpISub" and other != b):
        return None
    step = m.constants[other] * (-1 if steps[0].op == "OpISub" else 1)
    return inits[0], step


def trip_count(m: Module, blocks: Mapping[str, Block], header: Block) -> int | None:
    """How often a loop's body runs, when its exit test compares an induction variable with a
    constant; None when it cannot be read."""
    assert header.loop is not None
    merge = header.loop[0]
    test = header
    if len(test.successors) == 1 and test.successors[0] in blocks:  # the test in the next block
        test = blocks[test.successors[0]]
    branch = test.body[-1] if test.body else None
    if branch is None or branch.op != "OpBranchConditional" or merge not in branch.operands[1:3]:
        return None
    compare = m.defs.get(branch.operands[0])
    if compare is None or compare.op not in _COMPARE:
        return None
    a, b = compare.operands[1:3]
    var, bound, flip = (a, b, False) if b in m.constants else (b, a, True)
    induction = _induction(m, header, var)
    if bound not in m.constants or induction is None:
        return None
    i, step = induction
    limit, test_op = m.constants[bound], _COMPARE[compare.op]
    stay = branch.operands[1] != merge  # the loop goes on while the test is true
    trips = 0
    while (test_op(limit, i) if flip else test_op(i, limit)) == stay:
        trips, i = trips + 1, i + step
        if trips > MAX_TRIPS:
            return None
    return trips


class _Walk:
    """Longest paths through one function, loops collapsed into their trip count × their
    heaviest iteration (loop nesting is the only recursion: long bodies are iterated)."""

    def __init__(self, m: Module, blocks: list[Block], cost: Callable[[Block], int],
                 taken: Mapping[str, str] | None = None) -> None:
        self.m, self.cost = m, cost
        self.taken = taken or {}  # a block's label -> the one successor it branches to
        self.blocks = {b.label: b for b in blocks}
        self.unbounded: set[str] = set()
        self._memo: dict[tuple[str, frozenset[str]], int] = {}

    def successors(self, label: str) -> tuple[str, ...]:
        block = self.blocks[label]
        if block.loop:
            return (block.loop[0],)  # a loop: on to its merge
        return (self.taken[label],) if label in self.taken else block.successors

    def node(self, label: str, stops: frozenset[str]) -> int:
        """A block's weight, or a whole loop's when `label` heads one."""
        block = self.blocks[label]
        if block.loop is None:
            return self.cost(block)
        inner = stops | {label, block.loop[0]}
        iteration = self.cost(block) + max(
            (self.longest(s, inner) for s in block.successors if s not in inner), default=0)
        trips = trip_count(self.m, self.blocks, block)
        if trips is None:
            self.unbounded.add(label)
        return iteration * (1 if trips is None else trips)

    def order(self, start: str, stops: frozenset[str]) -> list[str]:
        """The blocks reachable from `start` before `stops`, in depth-first post-order."""
        done: set[str] = set()
        post: list[str] = []
        stack = [(start, iter(self.successors(start)))]
        on_stack = {start}
        while stack:
            label, rest = stack[-1]
            nxt = next((s for s in rest if s in self.blocks and s not in stops
                        and s not in done and s not in on_stack), None)
            if nxt is None:
                stack.pop()
                on_stack.discard(label)
                done.add(label)
                post.append(label)
            else:
                stack.append((nxt, iter(self.successors(nxt))))
                on_stack.add(nxt)
        return post

    def longest(self, start: str, stops: frozenset[str] = frozenset()) -> int:
        key = (start, stops)
        if key not in self._memo:
            best: dict[str, int] = {}
            for label in self.order(start, stops):  # successors first
                tail = [best[s] for s in self.successors(label) if s in best]
                best[label] = self.node(label, stops) + max(tail, default=0)
            self._memo[key] = best[start]
        return self._memo[key]


def weigh(text: str, sink: str | None = None, taken: Mapping[str, str] | None = None) -> Weight:
    """The weight of the entry point of `spirv-dis --raw-id` text; `sink` names the wrapper's
    result variable, whose stores are the interface's (not counted). `taken` fixes the
    successor of some of the entry point's branches (`spirv_eval.taken_paths`): the weight
    of the path those decisions take, the other branches at their heavier side."""
    m = module(text)
    sink_id = next((i for i, name in m.names.items() if name == sink), None)
    calls: dict[tuple[str, bool], int] = {}
    unbounded = 0

    def heaviest(function: str, transcendentals: bool) -> int:
        nonlocal unbounded
        key = (function, transcendentals)
        if key not in calls:
            calls[key] = 0  # GLSL has no recursion; this only guards a malformed module

            def cost(block: Block) -> int:
                return sum(
                    (transcendental(ins) if transcendentals else counted(m, ins, sink_id))
                    + (heaviest(ins.operands[1], transcendentals)
                       if ins.op == "OpFunctionCall" else 0)
                    for ins in block.body)
            blocks = m.functions[function]
            walk = _Walk(m, blocks, cost, taken if function == m.entry else None)
            calls[key] = walk.longest(blocks[0].label) if blocks else 0
            unbounded += len(walk.unbounded) if not transcendentals else 0
        return calls[key]

    total = sum(counted(m, ins, sink_id) for blocks in m.functions.values()
                for b in blocks for ins in b.body)
    return Weight(heaviest(m.entry, False), heaviest(m.entry, True), total, unbounded)
