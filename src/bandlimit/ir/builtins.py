"""Signatures of the GLSL built-in functions the IR can call (op `call`).

Each built-in has overloads written in a small pattern language, one string per overload,
`"result <- arg, arg, ..."`:

- `T` any float type (float, vec2-4), `I` int types, `U` uint types, `B` bool types; the first
  such letter binds a size and every later use of the same letter must match it;
- `N` any of float/int/uint of a bound size (for `abs`, `min`, ...; binds like `T`);
- `f` float, `i` int, `b` bool, `v2`/`v3`/`v4` vecN, `iv2` ivec2, `s` sampler2D;
- `BT` the bool vector of T's size, `M` any float matrix, `Mt` its transpose.

`resolve_builtin(name, arg_types)` returns the result type, or None when no overload matches.
"""

from __future__ import annotations

from bandlimit.ir.types import Type

_FLOAT1 = "T <- T"
BUILTINS: dict[str, tuple[str, ...]] = {
    # angle and trigonometry
    **{n: (_FLOAT1,) for n in (
        "radians", "degrees", "sin", "cos", "tan", "asin", "acos", "sinh", "cosh", "tanh",
        "asinh", "acosh", "atanh", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt",
        "floor", "trunc", "round", "roundEven", "ceil", "fract", "dFdx", "dFdy", "fwidth",
        "normalize",
    )},
    "atan": ("T <- T, T", "T <- T"),
    "pow": ("T <- T, T",),
    # common
    "abs": ("N <- N",),
    "sign": ("N <- N",),
    "mod": ("T <- T, T", "T <- T, f"),
    "min": ("N <- N, N", "T <- T, f", "I <- I, i"),
    "max": ("N <- N, N", "T <- T, f", "I <- I, i"),
    "clamp": ("N <- N, N, N", "T <- T, f, f", "I <- I, i, i"),
    "mix": ("T <- T, T, T", "T <- T, T, f", "T <- T, T, BT"),
    "step": ("T <- T, T", "T <- f, T"),
    "smoothstep": ("T <- T, T, T", "T <- f, f, T"),
    "isnan": ("BT <- T",),
    "isinf": ("BT <- T",),
    "floatBitsToInt": ("I <- T",),
    "floatBitsToUint": ("U <- T",),
    "intBitsToFloat": ("T <- I",),
    "uintBitsToFloat": ("T <- U",),
    # geometric
    "length": ("f <- T",),
    "distance": ("f <- T, T",),
    "dot": ("f <- T, T",),
    "cross": ("v3 <- v3, v3",),
    "faceforward": ("T <- T, T, T",),
    "reflect": ("T <- T, T",),
    "refract": ("T <- T, T, f",),
    # matrix
    "matrixCompMult": ("M <- M, M",),
    "transpose": ("Mt <- M",),
    "determinant": ("f <- M",),
    "inverse": ("M <- M",),
    # vector relational
    **{n: ("BT <- T, T", "BI <- I, I", "BU <- U, U") for n in (
        "lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual",
    )},
    "equal": ("BT <- T, T", "BI <- I, I", "BU <- U, U", "B <- B, B"),
    "notEqual": ("BT <- T, T", "BI <- I, I", "BU <- U, U", "B <- B, B"),
    "any": ("b <- B",),
    "all": ("b <- B",),
    "not": ("B <- B",),
    # textures
    "texture": ("v4 <- s, v2", "v4 <- s, v2, f"),
    "textureLod": ("v4 <- s, v2, f",),
    "textureGrad": ("v4 <- s, v2, v2, v2",),
    "textureSize": ("iv2 <- s, i",),
    "texelFetch": ("v4 <- s, iv2, i",),
}

_FIXED: dict[str, Type] = {
    "f": Type("float"), "i": Type("int"), "b": Type("bool"), "s": Type("sampler2D"),
    "v2": Type("float", 2), "v3": Type("float", 3), "v4": Type("float", 4),
    "iv2": Type("int", 2),
}
_GEN: dict[str, tuple[str, ...]] = {
    "T": ("float",), "I": ("int",), "U": ("uint",), "B": ("bool",), "N": ("float", "int", "uint"),
}


def _match(pattern: str, arg_types: tuple[Type, ...]) -> Type | None:
    result, _, params = pattern.partition(" <- ")
    names = [p.strip() for p in params.split(",")]
    if len(names) != len(arg_types):
        return None
    bound: dict[str, Type] = {}
    for name, ty in zip(names, arg_types):
        if name in _FIXED:
            if ty != _FIXED[name]:
                return None
        elif name in _GEN:
            if ty.length or ty.cols > 1 or ty.scalar not in _GEN[name]:
                return None
            if name in bound and bound[name] != ty:
                return None
            bound[name] = ty
        elif name.startswith("B") and name[1:] in _GEN:
            inner = bound.get(name[1:])
            if inner is None or ty != inner.with_scalar("bool"):
                return None
        elif name == "M":
            if not ty.is_matrix or ty.scalar != "float" or ("M" in bound and bound["M"] != ty):
                return None
            bound["M"] = ty
        else:
            raise AssertionError(f"bad builtin pattern {pattern!r}")
    if result in _FIXED:
        return _FIXED[result]
    if result in bound:
        return bound[result]
    if result.startswith("B") and result[1:] in bound:
        return bound[result[1:]].with_scalar("bool")
    if result in ("T", "I", "U") and bound:  # `T <- U` (uintBitsToFloat): the argument's size
        return next(iter(bound.values())).with_scalar(_GEN[result][0])  # type: ignore[arg-type]
    if result == "Mt":
        m = bound["M"]
        return Type("float", m.cols, m.n)
    raise AssertionError(f"bad builtin pattern {pattern!r}")


def resolve_builtin(name: str, arg_types: tuple[Type, ...]) -> Type | None:
    """The result type of calling GLSL built-in `name` on `arg_types`, or None (no overload)."""
    for pattern in BUILTINS.get(name, ()):
        result = _match(pattern, arg_types)
        if result is not None:
            return result
    return None


def is_builtin(name: str) -> bool:
    return name in BUILTINS
