"""Per-pixel inputs a host gives a fragment shader, and how our scenes bind them.

Two tables, in one place so that every scene (the plane, the sphere, hyperboloid and torus of
`render/scene.py`, a triangle mesh) extends them rather than re-deciding:

- `THREE_FRAGMENT_UNIFORMS`: what three.js injects before a `ShaderMaterial` fragment shader
  (`WebGLProgram`'s fragment prefix). Such a shader uses them undeclared; the front end
  declares them for itself, and the drop-in output leaves them to three.js again.
- `role_of` and `PLANE`: a varying's *role* (uv, position, normal) from its name and type,
  and, per role, the GLSL expressions of its value and screen derivatives on the plane, in
  the plane's coordinate `p` and its derivatives `dpdx`, `dpdy` (vec2; `render/wrapper.py`);
  `OBJECT`, the same on the objects and meshes, read from the wrapper's surface record (so a
  solid texture `shade(vec3 p)` draws on a sphere at its hit points, `vNormal` is its normal).

A varying with no role, or a role the scene does not bind, has no value to render with: the
caller reports it (`sources.py`: a diagnostic at its declaration).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

Role = Literal["uv", "position", "normal"]

# three.js r150+ `ShaderMaterial` fragment prefix: these three uniforms are declared for the
# fragment stage (modelViewMatrix, normalMatrix, projectionMatrix are vertex-only; a fragment
# shader that reads them declares them itself, and three.js sets them by name).
THREE_FRAGMENT_UNIFORMS: Mapping[str, str] = {
    "viewMatrix": "mat4",
    "cameraPosition": "vec3",
    "isOrthographic": "bool",
}
# What three.js (WebGL2) compiles before a `ShaderMaterial` fragment shader, in substance: ES
# 3.00, the ES 1.00 spellings mapped, precision, the injected uniforms. Validation of the three.js
# form (`front/glsl/validate.py`, `back/glsl/validate.py`) puts it before the text.
THREE_FRAGMENT_PRELUDE = "".join([
    "#version 300 es\n",
    "#define varying in\n",
    "layout(location = 0) out highp vec4 pc_fragColor;\n",
    "#define gl_FragColor pc_fragColor\n",
    "#define texture2D texture\n",
    "precision highp float;\n",
    "precision highp int;\n",
    *(f"uniform {t} {name};\n" for name, t in THREE_FRAGMENT_UNIFORMS.items()),
])
# Uniforms three.js sets by name on every material (declared or not by the shader).
THREE_OBJECT_UNIFORMS: Mapping[str, str] = {
    "modelMatrix": "mat4",
    "modelViewMatrix": "mat4",
    "projectionMatrix": "mat4",
    "normalMatrix": "mat3",
    **THREE_FRAGMENT_UNIFORMS,
}

# A name's stem (without a leading `v`, `v_`, `f_`, `in_`, `frag`), lower-cased, names the role
# when it is one of these or ends in one of the suffixes.
_PREFIX = re.compile(r"^(?:v_|f_|in_|frag_?|v(?=[A-Z_]))")
_NORMAL_NAMES = frozenset({"n", "nrm", "norm", "normal", "normals"})
_POSITION_NAMES = frozenset({"p", "pos", "position", "point", "xyz"})


def role_of(name: str, glsl_type: str) -> Role | None:
    """The role of a varying (or of `shade(vec3 p)`'s `p`): every vec2 is a surface (texture)
    coordinate; a vec3 named like a normal (`vNormal`, `normal`, `vN`) is the normal, one named
    like a position (`vPosition`, `vWorldPosition`, `vPos`, `p`) the position; else None."""
    if glsl_type == "vec2":
        return "uv"
    if glsl_type != "vec3":
        return None
    stem = (_PREFIX.sub("", name) or name).lower()
    if stem in _NORMAL_NAMES or stem.endswith("normal"):
        return "normal"
    if stem in _POSITION_NAMES or stem.endswith(("pos", "position")):
        return "position"
    return None


@dataclass(frozen=True, slots=True)
class Binding:
    """GLSL expressions of an input's value and screen derivatives on a surface, over the
    surface's `p`, `dpdx`, `dpdy` (the wrapper's names)."""

    value: str
    dx: str
    dy: str


# The infinite plane z = 0 with texture coordinate p = (x, y) and upward normal.
PLANE: Mapping[Role, Binding] = {
    "uv": Binding("p", "dpdx", "dpdy"),
    "position": Binding("vec3(p, 0.0)", "vec3(dpdx, 0.0)", "vec3(dpdy, 0.0)"),
    "normal": Binding("vec3(0.0, 0.0, 1.0)", "vec3(0.0)", "vec3(0.0)"),
}

# The objects (sphere, hyperboloid, torus: `render/geometry.py`): every attribute is a field of
# the surface record the wrapper looks up once per ray (`blr_Surface blr_a = blr_surface(d)`),
# with its analytic screen derivatives; uv is the object's parametrisation, position the hit
# point, normal the unit normal facing the eye.
SURFACE_RECORD = "blr_a"
OBJECT: Mapping[Role, Binding] = {
    role: Binding(f"{SURFACE_RECORD}.{role}", f"{SURFACE_RECORD}.d{role}dx",
                  f"{SURFACE_RECORD}.d{role}dy")
    for role in ("uv", "position", "normal")}

SCENE_BINDINGS: Mapping[str, Mapping[Role, Binding]] = {
    "plane": PLANE, "sphere": OBJECT, "hyperboloid": OBJECT, "torus": OBJECT,
    "mesh": OBJECT}  # a triangle mesh (`render/mesh.py`) fills the same record per fragment

# The names animated shaders give their clock, a float uniform: Shadertoy (`iTime`, the older
# `iGlobalTime`), glslCanvas / the Book of Shaders (`u_time`), three.js examples (`uTime`,
# `time`). Verification draws such a shader at several times; `--shutter` averages over one
# interval of it (`analysis/time_kernel.py`, `render/sampling.py`).
TIME_UNIFORMS: tuple[str, ...] = ("iTime", "iGlobalTime", "u_time", "uTime", "time")


def binding(name: str, glsl_type: str, scene: str = "plane") -> Binding | None:
    """How `scene` binds the input `glsl_type name`, or None when it cannot (a scene with no
    table yet binds nothing: its diagnostic names the input, never a wrong value)."""
    role = role_of(name, glsl_type)
    return SCENE_BINDINGS.get(scene, {}).get(role) if role is not None else None


def unbound_hint(scene: str = "plane") -> str:
    """What a user can do about an input with no binding."""
    return (f"the {scene} binds a vec2 varying as the surface coordinate (UV), a vec3 named like "
            "a position (vPosition, vWorldPosition, vPos) as the point and one named like a normal "
            "(vNormal) as the normal; rename the input, or make it a uniform")
