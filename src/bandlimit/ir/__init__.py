"""The IR: an immutable, hash-consed, typed expression DAG — the one currency of every layer.

Specification
=============

Purity. After lowering, a shader is a pure function from its spatial input and uniforms to one
value. There are no statements: user functions are inlined, constant-bound loops unrolled,
`if/else` and `?:` become `select`, locals are SSA values (a name for a node), `out`/`inout`
parameters are results. Evaluation order is therefore irrelevant, and both branches of a
`select` may be evaluated (no op has side effects; integer division by zero is not folded).

Nodes. `Node(op, type, args, attr)` (`node.py`) is interned: equal (op, type, args, attr) give
the same object, so `a is b` is structural equality and equal sub-expressions are one node.
Spans (`Program.spans`) and user names (`Program.names`) are side tables keyed by node.
Analyses return side tables too; passes return new nodes (`node.rebuild`).

Types (`types.py`): float/int/uint/bool scalars, vectors, float matrices, arrays, sampler2D.
Every node's type is explicit; `ops.infer_type` is the typing rule, `verify()` rechecks it.
Implicit conversions of the source language are explicit `construct` nodes.

Ops (`ops.py`; builders with typing and constant folding in `build.py`):

- `const`   attr = flat tuple of float32/int32/uint32/bool values (matrices column-major).
- `input`   attr = name; the per-pixel spatial input (`p`, `fragCoord`, `gl_FragCoord`) and,
            in band-limited programs, its screen derivatives `dpdx`, `dpdy`.
- `uniform` attr = name; per-draw values and samplers.
- `construct` args = parts; GLSL constructor semantics for `type` (conversion, broadcast of one
            scalar, concatenation, matrix diagonal/resize, array constructors).
- `swizzle` attr = tuple of component indices of a vector arg (`.yx` = (1, 0)).
- `index`   args = (array|matrix|vector, int); element type. Constant indices of vectors are
            swizzles.
- `neg not bitnot` unary; `add sub mul div rem` arithmetic with GLSL's scalar broadcasting
            (`mul` of matrices and vectors is the linear-algebra product); `lt le gt ge` on
            scalars and `eq ne` on any equal types give bool; `and or xor` on bools;
            `bitand bitor bitxor shl shr` on integers.
- `select`  args = (bool cond, a, b): `cond ? a : b`.
            attr None, or `"branch"` (`build.branch`): emitted as a real `if`.
- `call`    attr = GLSL built-in name; typed by `builtins.resolve_builtin`.
- `helper`  attr = `bl_*` band-limited helper of the rule table; type explicit.

Band-limited nodes. A node is *band-limited* when its value at a pixel equals the Gaussian
convolution (σ = 1 pixel, mapped through the input's Jacobian) of the original sub-expression;
`analysis/` computes which nodes are, as a side table, never as a node property.
"""

from bandlimit.ir.build import (
    add,
    bconst,
    binary,
    call,
    component,
    const,
    construct,
    div,
    fconst,
    helper,
    iconst,
    index,
    input_,
    mul,
    neg,
    select,
    splat_value,
    sub,
    swizzle,
    unary,
    uniform,
)
from bandlimit.ir.dump import dump, dump_node
from bandlimit.ir.node import Node, rebuild, topological, use_counts
from bandlimit.ir.ops import IRTypeError, Op, infer_type
from bandlimit.ir.program import Entry, Program, Uniform
from bandlimit.ir.types import (
    BOOL,
    FLOAT,
    INT,
    SAMPLER2D,
    UINT,
    VEC2,
    VEC3,
    VEC4,
    Type,
    parse_type_name,
)
from bandlimit.ir.verify import IRVerifyError, verify

__all__ = [
    "BOOL", "FLOAT", "INT", "SAMPLER2D", "UINT", "VEC2", "VEC3", "VEC4", "Entry", "IRTypeError",
    "IRVerifyError", "Node", "Op", "Program", "Type", "Uniform", "add", "bconst", "binary", "call",
    "component", "const", "construct", "div", "dump", "dump_node", "fconst", "helper", "iconst",
    "index", "infer_type", "input_", "mul", "neg", "parse_type_name", "rebuild", "select",
    "splat_value", "sub", "swizzle", "topological", "unary", "uniform", "use_counts", "verify",
]
