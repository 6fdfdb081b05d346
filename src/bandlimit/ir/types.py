"""GLSL value types as frozen, comparable records.

A `Type` is a scalar kind plus a shape: vector size `n` (1 = scalar), matrix columns `cols`
(1 = not a matrix; a matrix is `cols` column vectors of `n` floats, GLSL's matCxR), and array
`length` (0 = not an array). Structs never reach the IR: the front end splits them into fields.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Scalar = Literal["float", "int", "uint", "bool", "sampler2D", "void"]

_VEC_PREFIX: dict[str, str] = {"float": "", "int": "i", "uint": "u", "bool": "b"}


@dataclass(frozen=True, slots=True)
class Type:
    scalar: Scalar
    n: int = 1
    cols: int = 1
    length: int = 0

    @property
    def is_scalar(self) -> bool:
        return self.n == 1 and self.cols == 1 and self.length == 0 and self.scalar not in (
            "sampler2D",
            "void",
        )

    @property
    def is_vector(self) -> bool:
        return self.n > 1 and self.cols == 1 and self.length == 0

    @property
    def is_matrix(self) -> bool:
        return self.cols > 1 and self.length == 0

    @property
    def is_array(self) -> bool:
        return self.length > 0

    @property
    def is_numeric(self) -> bool:
        return self.scalar in ("float", "int", "uint") and self.length == 0

    @property
    def is_float(self) -> bool:
        return self.scalar == "float" and self.length == 0

    @property
    def components(self) -> int:
        """Number of scalar components of one value (arrays: all elements)."""
        return self.n * self.cols * max(self.length, 1)

    @property
    def element(self) -> Type:
        """The element of an array, the column of a matrix, or the component of a vector."""
        if self.length:
            return Type(self.scalar, self.n, self.cols)
        if self.cols > 1:
            return Type(self.scalar, self.n)
        if self.n > 1:
            return Type(self.scalar)
        raise ValueError(f"{self} has no elements")

    def with_scalar(self, scalar: Scalar) -> Type:
        return Type(scalar, self.n, self.cols, self.length)

    def with_n(self, n: int) -> Type:
        return Type(self.scalar, n)

    def array_of(self, length: int) -> Type:
        return Type(self.scalar, self.n, self.cols, length)

    @property
    def glsl(self) -> str:
        """The GLSL spelling: `float`, `vec3`, `ivec2`, `mat3`, `mat2x3`, `float[4]`."""
        base = self._base_glsl()
        return f"{base}[{self.length}]" if self.length else base

    def _base_glsl(self) -> str:
        if self.scalar in ("sampler2D", "void"):
            return self.scalar
        if self.cols > 1:
            return f"mat{self.cols}" if self.cols == self.n else f"mat{self.cols}x{self.n}"
        if self.n == 1:
            return self.scalar
        return f"{_VEC_PREFIX[self.scalar]}vec{self.n}"

    def __str__(self) -> str:
        return self.glsl


FLOAT = Type("float")
INT = Type("int")
UINT = Type("uint")
BOOL = Type("bool")
VEC2 = Type("float", 2)
VEC3 = Type("float", 3)
VEC4 = Type("float", 4)
SAMPLER2D = Type("sampler2D")
VOID = Type("void")


def parse_type_name(name: str) -> Type | None:
    """The `Type` a GLSL type keyword names (`vec3`, `mat2x3`, `bvec2`, ...), or None."""
    if name in ("float", "int", "uint", "bool", "sampler2D", "void"):
        return Type(name)  # type: ignore[arg-type]
    for prefix, scalar in (("", "float"), ("i", "int"), ("u", "uint"), ("b", "bool")):
        if name.startswith(prefix + "vec") and name[len(prefix) + 3 :] in ("2", "3", "4"):
            return Type(scalar, int(name[-1]))  # type: ignore[arg-type]
    if name.startswith("mat"):
        dims = name[3:]
        if dims in ("2", "3", "4"):
            return Type("float", int(dims), int(dims))
        if len(dims) == 3 and dims[1] == "x" and dims[0] in "234" and dims[2] in "234":
            return Type("float", int(dims[2]), int(dims[0]))
    return None
