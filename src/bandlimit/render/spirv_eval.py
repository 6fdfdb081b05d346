"""Which way each branch of optimised SPIR-V goes at given inputs: the dynamic path's cost.

The static cost (`spirv.weigh`) counts the heaviest path: the most any pixel can run. A branch
that skips work where it is not needed (a faded octave, `rewrite/noise.py`) does not lower that
figure, only what the pixels that take it run. `taken_paths(text, inputs)` evaluates, in numpy
and float32, the condition of every `OpBranchConditional` of the entry point whose value
follows from the inputs alone (constants, loads of `Input` variables, the arithmetic below, and
φs of the acyclic part, each point's φ taking the value of the edge it came by; a loop, a
memory load or an op outside that set leaves the branch unresolved), at many points at
once; `spirv.weigh(..., taken=...)` then counts the path one pattern of decisions takes, with
unresolved branches at their heavier side. docs/measurement.md ("Dynamic path").
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np

from bandlimit.render.spirv import Block, Instruction, parse

Array = np.ndarray

_BINARY: Mapping[str, Callable[[Array, Array], Array]] = {
    "OpFAdd": np.add, "OpFSub": np.subtract, "OpFMul": np.multiply, "OpFDiv": np.divide,
    "OpIAdd": np.add, "OpISub": np.subtract, "OpIMul": np.multiply,
    "OpVectorTimesScalar": np.multiply,
    "OpFOrdGreaterThan": np.greater, "OpFOrdLessThan": np.less,
    "OpFOrdGreaterThanEqual": np.greater_equal, "OpFOrdLessThanEqual": np.less_equal,
    "OpFOrdEqual": np.equal, "OpFOrdNotEqual": np.not_equal,
    "OpFUnordGreaterThan": np.greater, "OpFUnordLessThan": np.less,
    "OpFUnordGreaterThanEqual": np.greater_equal, "OpFUnordLessThanEqual": np.less_equal,
    "OpSGreaterThan": np.greater, "OpSLessThan": np.less, "OpSGreaterThanEqual": np.greater_equal,
    "OpSLessThanEqual": np.less_equal, "OpIEqual": np.equal, "OpINotEqual": np.not_equal,
    "OpLogicalAnd": np.logical_and, "OpLogicalOr": np.logical_or,
    "OpLogicalEqual": np.equal, "OpLogicalNotEqual": np.not_equal,
}
_EXT: Mapping[str, Callable[..., Array]] = {
    "Exp": np.exp, "Exp2": np.exp2, "Log": np.log, "Log2": np.log2, "Sqrt": np.sqrt,
    "InverseSqrt": lambda x: 1 / np.sqrt(x), "FAbs": np.abs, "Floor": np.floor,
    "Fract": lambda x: x - np.floor(x), "Sin": np.sin, "Cos": np.cos, "FMin": np.minimum,
    "FMax": np.maximum, "Pow": np.power, "Fma": lambda a, b, c: a * b + c,
    "FClamp": lambda x, lo, hi: np.minimum(np.maximum(x, lo), hi),
    "FMix": lambda a, b, t: a + (b - a) * t,
    "Length": lambda x: np.sqrt(np.sum(x * x, axis=-1, keepdims=True)),
}


class Unresolved(Exception):
    """A value that does not follow from the inputs alone."""


class Evaluator:
    """Values of a module's result ids at `inputs` (Input variable name → (points, n) array)."""

    def __init__(self, text: str, inputs: Mapping[str, Array],
                 blocks: Sequence[Block] = (), uniforms: Mapping[str, object] | None = None
                 ) -> None:
        self.uniforms = dict(uniforms or {})  # a uniform's name -> its value (the renderer's)
        self.members: dict[tuple[str, int], str] = {}
        self.blocks = {b.label: b for b in blocks}  # the entry point's, for φ and edges
        self.preds: dict[str, list[str]] = {}
        self.phi_block: dict[str, str] = {}
        for b in blocks:
            for succ in b.successors:
                self.preds.setdefault(succ, []).append(b.label)
            for ins in b.body:
                if ins.op == "OpPhi" and ins.result is not None:
                    self.phi_block[ins.result] = b.label
        self.edges: dict[tuple[str, str], Array] = {}
        self.defs: dict[str, Instruction] = {}
        self.names: dict[str, str] = {}
        for ins in parse(text):
            if ins.op == "OpName":
                self.names[ins.operands[0]] = " ".join(ins.operands[1:]).strip('"')
            elif ins.op == "OpMemberName":
                self.members[(ins.operands[0], int(ins.operands[1]))] = (
                    " ".join(ins.operands[2:]).strip('"'))
            elif ins.result is not None:
                self.defs[ins.result] = ins
        self.inputs = {k: np.asarray(v, dtype=np.float32) for k, v in inputs.items()}
        self.points = len(next(iter(self.inputs.values())))
        self.memo: dict[str, Array] = {}

    def value(self, id_: str) -> Array:
        if id_ not in self.memo:
            self.memo[id_] = self._compute(id_)
        return self.memo[id_]

    def executed(self, label: str) -> Array:
        """Per point: whether the block runs (an acyclic region: loops are unresolved)."""
        block = self.blocks.get(label)
        if block is None or block.loop is not None:
            raise Unresolved(f"block {label}")
        preds = self.preds.get(label, [])
        if not preds:
            return np.ones((self.points, 1), dtype=bool)
        out = np.zeros((self.points, 1), dtype=bool)
        for pred in preds:
            out = out | self.edge(pred, label)
        return out

    def edge(self, pred: str, label: str) -> Array:
        """Per point: whether control goes from block `pred` to block `label`."""
        key = (pred, label)
        if key not in self.edges:
            block = self.blocks[pred]
            last = block.body[-1] if block.body else None
            if block.loop is not None or last is None:
                raise Unresolved(f"edge from {pred}")
            here = np.broadcast_to(self.executed(pred), (self.points, 1))
            if last.op == "OpBranch":
                self.edges[key] = here
            elif last.op == "OpBranchConditional":
                cond = np.broadcast_to(self.value(last.operands[0]), (self.points, 1))
                yes, no = last.operands[1], last.operands[2]
                taken = (cond if yes == label else np.zeros_like(here)) | (
                    ~cond if no == label else np.zeros_like(here))
                self.edges[key] = here & taken
            else:
                raise Unresolved(last.op)
        return self.edges[key]

    def _uniform(self, type_id: str, pointer: str) -> Array:
        """A load of a member of the default uniform block (`-R`) whose value is known."""
        chain = self.defs.get(pointer)
        if (chain is None or not chain.op.endswith("AccessChain")
                or len(chain.operands) not in (3, 4)):
            raise Unresolved(f"load through {pointer}")
        var = self.defs.get(chain.operands[1])
        ptr = self.defs.get(var.operands[0]) if var is not None else None
        indices = [self.defs.get(i) for i in chain.operands[2:]]
        if ptr is None or any(i is None or i.op != "OpConstant" for i in indices):
            raise Unresolved("a load that is no uniform")
        picks = [int(i.operands[1]) for i in indices if i is not None]
        name = self.members.get((ptr.operands[1], picks[0]))
        if name not in self.uniforms:
            raise Unresolved(f"uniform {name}")
        value = np.atleast_1d(np.asarray(self.uniforms[name], dtype=np.float64))
        if len(picks) == 2:  # a component of a vector member
            value = value[picks[1]:picks[1] + 1]
        t = self.defs[type_id]
        value = value[:int(t.operands[1]) if t.op == "OpTypeVector" else 1]
        kind = self._scalar_type(type_id)
        return value.reshape(1, -1).astype(np.float32 if kind == "f" else np.int64)

    def _phi(self, id_: str, ins: Instruction) -> Array:
        label = self.phi_block.get(id_)
        if label is None:
            raise Unresolved("φ outside the entry point")
        out: Array | None = None
        for value, pred in zip(ins.operands[1::2], ins.operands[2::2]):
            v = self.value(value)
            mask = self.edge(pred, label)
            v = np.broadcast_to(v, (self.points, v.shape[-1]))
            out = np.where(mask, v, out if out is not None else np.zeros_like(v))
        if out is None:
            raise Unresolved("empty φ")
        return out

    def _scalar_type(self, type_id: str) -> str:
        t = self.defs[type_id]
        while t.op in ("OpTypeVector", "OpTypeMatrix"):
            t = self.defs[t.operands[0]]
        return {"OpTypeFloat": "f", "OpTypeInt": "i", "OpTypeBool": "b"}.get(t.op, "?")

    def _constant(self, ins: Instruction) -> Array:
        kind = self._scalar_type(ins.operands[0])
        if ins.op == "OpConstantTrue" or ins.op == "OpConstantFalse":
            return np.full((1, 1), ins.op == "OpConstantTrue")
        if ins.op == "OpConstantComposite":
            parts = [self.value(c) for c in ins.operands[1:]]
            if self.defs[ins.operands[0]].op == "OpTypeMatrix":
                return np.stack([p[:, :] for p in parts], axis=1)  # (1, columns, rows)
            return np.concatenate(parts, axis=-1)
        if kind == "f":
            return np.full((1, 1), float(ins.operands[1]), dtype=np.float32)
        if kind == "i":
            return np.full((1, 1), int(ins.operands[1]), dtype=np.int64)
        raise Unresolved(ins.op)

    def _compute(self, id_: str) -> Array:
        ins = self.defs.get(id_)
        if ins is None:
            raise Unresolved(id_)
        op, ops = ins.op, ins.operands
        if op.startswith("OpConstant"):
            return self._constant(ins)
        if op == "OpPhi":
            return self._phi(id_, ins)
        if op == "OpLoad":
            name = self.names.get(ops[1])
            if name in self.inputs:
                return self.inputs[name]
            return self._uniform(ops[0], ops[1])
        args = [self.value(a) for a in ops[1:]] if op not in ("OpExtInst", "OpCompositeExtract",
                                                                "OpVectorShuffle") else []
        if op in _BINARY:
            out = _BINARY[op](*args)
            return out.astype(np.float32) if out.dtype == np.float64 else out
        if op in ("OpFNegate", "OpSNegate"):
            return -args[0]
        if op == "OpLogicalNot":
            return np.logical_not(args[0])
        if op == "OpSelect":
            return np.where(args[0], args[1], args[2])
        if op == "OpDot":
            return np.sum(args[0] * args[1], axis=-1, keepdims=True)
        if op == "OpCompositeConstruct":
            return np.concatenate([np.broadcast_to(a, (self.points, a.shape[-1])) for a in args],
                                  axis=-1)
        if op == "OpMatrixTimesVector":  # Σ_c column_c · v_c
            m, v = args
            return np.einsum("pcr,pc->pr", np.broadcast_to(m, (self.points, *m.shape[1:])),
                             np.broadcast_to(v, (self.points, v.shape[-1])))
        if op == "OpCompositeExtract":
            whole = self.value(ops[1])
            if whole.ndim != 2 or len(ops) != 3:
                raise Unresolved(op)
            k = int(ops[2])
            return whole[:, k:k + 1]
        if op == "OpVectorShuffle":
            a, b = self.value(ops[1]), self.value(ops[2])
            joined = np.concatenate([np.broadcast_to(a, (self.points, a.shape[-1])),
                                     np.broadcast_to(b, (self.points, b.shape[-1]))], axis=-1)
            return joined[:, [int(i) for i in ops[3:]]]
        if op == "OpExtInst" and ops[2] in _EXT:
            return _EXT[ops[2]](*[self.value(a) for a in ops[3:]]).astype(np.float32)
        raise Unresolved(op)


def taken_paths(text: str, inputs: Mapping[str, Array],
                uniforms: Mapping[str, object] | None = None
                ) -> list[tuple[dict[str, str], int]]:
    """The distinct patterns of decisions the points of `inputs` take — each a map from a
    block's label to the successor it branches to — with how many points take each;
    `uniforms` gives the values of uniforms the conditions may read."""
    from bandlimit.render.spirv import module

    m = module(text)
    ev = Evaluator(text, inputs, m.functions.get(m.entry, []), uniforms)
    labels: list[tuple[str, tuple[str, str]]] = []
    columns: list[Array] = []
    with np.errstate(all="ignore"):
        for block in m.functions.get(m.entry, []):
            last = block.body[-1] if block.body else None
            if last is None or last.op != "OpBranchConditional" or block.loop is not None:
                continue
            try:
                cond = ev.value(last.operands[0])
            except (Unresolved, KeyError, ValueError, IndexError, RecursionError):
                continue
            labels.append((block.label, (last.operands[1], last.operands[2])))
            columns.append(np.broadcast_to(cond, (ev.points, 1))[:, 0].astype(bool))
    if not columns:
        return [({}, ev.points)]
    decisions = np.stack(columns, axis=1)
    patterns, counts = np.unique(decisions, axis=0, return_counts=True)
    return [({label: (yes if d else no) for (label, (yes, no)), d in zip(labels, row)}, int(n))
            for row, n in zip(patterns, counts)]
