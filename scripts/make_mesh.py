"""Write the shipped mesh: a UV-mapped (2, 3) torus knot as an OBJ file.

    PYTHONPATH=src .venv/bin/python scripts/make_mesh.py [--tubular 96] [--radial 12]
        [-o src/bandlimit/shaders/meshes/torusknot.obj]

The knot follows three.js's `TorusKnotGeometry(1, 0.3, tubular, radial, 2, 3)`: the curve
((2 + cos 1.5u)/2 · (cos u, sin u), sin(1.5u)/2), u ∈ [0, 4π), a tube of radius 0.3 around it
in the frame (T, N = B × T, B = T × (P(u) + P(u + ε))), uv = (i / tubular, j / radial) with
the seams' vertices duplicated (u = 1 beside u = 0), normals the tube's radial directions.
`--tubular 96 --radial 12` gives 2304 triangles. The output is deterministic (fixed
formatting), so regenerating it leaves the committed file unchanged.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "src/bandlimit/shaders/meshes/torusknot.obj"


def _curve(u: float, p: int = 2, q: int = 3, radius: float = 1.0) -> tuple[float, float, float]:
    cs = math.cos(q / p * u)
    return (radius * (2 + cs) * 0.5 * math.cos(u), radius * (2 + cs) * 0.5 * math.sin(u),
            radius * math.sin(q / p * u) * 0.5)


def _sub(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float]:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(a: tuple[float, ...]) -> tuple[float, float, float]:
    n = math.sqrt(sum(x * x for x in a))
    return (a[0] / n, a[1] / n, a[2] / n)


def torus_knot(tubular: int, radial: int, tube: float = 0.3, p: int = 2) -> str:
    lines = [f"# (2, 3) torus knot, tube {tube}, {tubular} x {radial} quads "
             f"({2 * tubular * radial} triangles); scripts/make_mesh.py"]
    uvs, normals = [], []
    for i in range(tubular + 1):
        u = i / tubular * p * 2 * math.pi
        p1, p2 = _curve(u), _curve(u + 0.01)
        t = _sub(p2, p1)
        n = (p2[0] + p1[0], p2[1] + p1[1], p2[2] + p1[2])
        b = _unit(_cross(t, n))
        n = _unit(_cross(b, t))
        for j in range(radial + 1):
            v = j / radial * 2 * math.pi
            cx, cy = -tube * math.cos(v), tube * math.sin(v)
            d = tuple(cx * n[k] + cy * b[k] for k in range(3))
            lines.append("v {:.6f} {:.6f} {:.6f}".format(*(p1[k] + d[k] for k in range(3))))
            uvs.append(f"vt {i / tubular:.6f} {j / radial:.6f}")
            normals.append("vn {:.6f} {:.6f} {:.6f}".format(*_unit(d)))
    lines += uvs + normals
    for i in range(tubular):
        for j in range(radial):
            a, b_ = i * (radial + 1) + j + 1, (i + 1) * (radial + 1) + j + 1
            corners = (a, b_, b_ + 1, a + 1)
            lines.append("f " + " ".join(f"{c}/{c}/{c}" for c in corners))
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tubular", type=int, default=96)
    parser.add_argument("--radial", type=int, default=12)
    parser.add_argument("-o", "--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(torus_knot(args.tubular, args.radial))
    print(f"{args.out}: {2 * args.tubular * args.radial} triangles")


if __name__ == "__main__":
    main()
