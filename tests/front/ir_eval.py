"""A numpy interpreter of IR DAGs for the front-end tests: ops through `ir.fold` (the IR's own
constant-folding semantics), built-in calls through numpy float32 formulas."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from bandlimit.ir import Node, topological
from bandlimit.ir.fold import as_array, fold, normalize

F = np.float32
Fn = Callable[..., np.ndarray]


def _mod(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return x - y * np.floor(x / y)


def _smoothstep(a: np.ndarray, b: np.ndarray, x: np.ndarray) -> np.ndarray:
    t = np.clip((x - a) / (b - a), 0, 1)
    return t * t * (3 - 2 * t)


CALLS: dict[str, Fn] = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan, "exp": np.exp, "log": np.log, "sqrt": np.sqrt,
    "abs": np.abs, "floor": np.floor, "ceil": np.ceil, "fract": lambda x: x - np.floor(x),
    "trunc": np.trunc, "sign": np.sign, "exp2": np.exp2, "log2": np.log2,
    "step": lambda e, x: (x >= e).astype(F), "mix": lambda a, b, t: a + (b - a) * t,
    "min": np.minimum, "max": np.maximum, "clamp": lambda x, a, b: np.minimum(np.maximum(x, a), b),
    "smoothstep": _smoothstep, "mod": _mod, "pow": np.power,
    "dot": lambda a, b: np.array([np.sum(a * b)], F), "length": lambda a: np.array([np.sqrt(np.sum(a * a))], F),
    "distance": lambda a, b: np.array([np.sqrt(np.sum((a - b) ** 2))], F),
    "normalize": lambda a: a / np.sqrt(np.sum(a * a)),
    "lessThan": np.less, "lessThanEqual": np.less_equal, "greaterThan": np.greater,
    "greaterThanEqual": np.greater_equal, "equal": np.equal, "notEqual": np.not_equal,
    "any": lambda b: np.array([np.any(b)]), "all": lambda b: np.array([np.all(b)]), "not": np.logical_not, "atan": lambda y, x=None: np.arctan(y) if x is None else np.arctan2(y, x),
}


def evaluate(root: Node, env: Mapping[str, Any]) -> np.ndarray:
    """The value of `root` with inputs and uniforms taken from `env` (name -> value)."""
    vals: dict[Node, tuple[Any, ...]] = {}
    for node in topological(root):
        if node.op == "const":
            vals[node] = node.attr
        elif node.op in ("input", "uniform"):
            vals[node] = normalize(env[node.attr], node.type)
        elif node.op == "call":
            args = [as_array(vals[a], a.type) for a in node.args]
            if node.attr == "transpose":  # column-major cols x rows -> rows x cols
                t = node.args[0].type
                vals[node] = normalize(args[0].reshape(t.cols, t.n).T.reshape(-1), node.type)
                continue
            with np.errstate(all="ignore"):
                out = np.asarray(CALLS[node.attr](*args), dtype=F if node.type.scalar == "float" else None)
            vals[node] = normalize(np.broadcast_to(out, (node.type.components,)), node.type)
        else:
            out = fold(node.op, node.type, [(vals[a], a.type) for a in node.args], node.attr)
            assert out is not None, f"cannot evaluate {node!r}"
            vals[node] = out
    return as_array(vals[root], root.type)


def gpu_image(src: str, entry: Any, size: int, coord_expr: str,
              uniforms: Mapping[str, Any]) -> np.ndarray:
    """The unmodified source rendered on llvmpipe at `coord_expr`: (size, size, 4), row 0 at the
    bottom (pixel (row, col) has gl_FragCoord.xy = (col + 0.5, row + 0.5))."""
    from bandlimit.front.glsl import wrap_user_source
    from bandlimit.render.quad import render_fragment

    text = wrap_user_source(src, entry, coord_expr=coord_expr, target="glsl330")
    return render_fragment(text, size, size, dict(uniforms))


def input_value(entry: Any, coord: tuple[float, float]) -> dict[str, Any]:
    """The `env` entry for the spatial input at a vec2 coordinate (gl_FragCoord gets z, w)."""
    if entry.kind == "main":
        return {"gl_FragCoord": (*coord, 0.5, 1.0)}
    return {entry.param: coord}
