"""Triangle meshes from OBJ files, rasterised with OpenGL (issue 16, item 3).

Reading. `read_obj` takes the subset of Wavefront OBJ a UV-mapped mesh needs: `v x y z [w]`,
`vt u v [w]`, `vn x y z` and `f` with two or more corners written `v/vt` or `v/vt/vn`
(indices from 1, negative ones relative to the end); a polygon (a quad, ...) is split into a
fan of triangles from its first corner. Every corner needs a `vt`: the texture coordinate is
the shader's `p`. Without `vn` the normals are the area-weighted mean of the face normals
around each position. `o`, `g`, `s`, `mtllib`, `usemtl`, `l`, `p` and comments are ignored;
anything else, a bad number or index, is a diagnostic at its file:line:col (exit 2).
Triangles of zero area are dropped (they cover no pixel). The mesh is then centred (its
bounding box's centre at the origin) and scaled to a unit bounding sphere, so one set of orbit
views frames every mesh (`scene.scene_for`); normals are unchanged by that.

Drawing. The vertex buffer is not indexed: each of a triangle's three vertices carries its own
position and, as `flat` attributes, the triangle's three corners, uvs and normals, which the
fragment stage reads (`geometry.MESH`). The vertex stage projects with the view's camera as a
4×4 matrix (`projection`): the window position of a point X is the s with d(s) ∥ X − eye, so
with M = [dirdx dirdy dir0], (u, v, w) = M⁻¹(X − eye) and s = (u/w, v/w); w is the depth
along the view axis, which gives the usual perspective depth. A sub-pixel jitter o shifts
every window position by o, so the fragment at pixel centre c sees the point of the
unjittered window position c − o: its ray is `blr_ray(c − o)`, and the fragment stage
intersects that ray with the fragment's triangle (the attributes and their derivatives follow
analytically, as on the analytic surfaces). One draw is one sample per pixel: a supersampled
render is one draw per offset of the sample table (`sampling.MeshFrame`), each into a scratch
target with a depth buffer, added into the accumulation target with the sample's weight.
"""

from __future__ import annotations

import functools
import math
import os
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import moderngl
import numpy as np

from bandlimit.diagnostics import BandlimitError, Diagnostic, SourceFile, Span
from bandlimit.render.context import gl_context
from bandlimit.render.quad import FloatTarget, QuadProgram, ShaderCompileError, compile_quad
from bandlimit.render.scene import Camera, View

MAX_MESH_BYTES = 64 << 20  # an OBJ file larger than this is refused (about 1M triangles)
_IGNORED = frozenset({"o", "g", "s", "mtllib", "usemtl", "l", "p", "vp"})
_HINT = ("give `v x y z`, `vt u v`, optional `vn x y z` and faces `f v/vt v/vt v/vt` or "
         "`f v/vt/vn ...` (indices from 1; negative ones count from the end)")


@dataclass(frozen=True)
class Mesh:
    """Triangles with per-corner attributes, float32, in the normalised frame."""

    positions: np.ndarray  # (T, 3, 3)
    uvs: np.ndarray  # (T, 3, 2)
    normals: np.ndarray  # (T, 3, 3), unit

    @property
    def triangles(self) -> int:
        return int(self.positions.shape[0])


def _error(file: SourceFile, line: int, col: int, width: int, message: str) -> BandlimitError:
    span = Span(file, line, col, line, col + max(1, width))
    return BandlimitError([Diagnostic(message, span=span, hint=_HINT)])


def _fields(text: str) -> list[tuple[int, str]]:
    """The whitespace-separated fields of a line with their 1-based columns."""
    out, col = [], 0
    for part in text.split():
        col = text.index(part, col)
        out.append((col + 1, part))
        col += len(part)
    return out


def read_obj(text: str, path: str = "<mesh>") -> Mesh:
    """Parse OBJ text (see the module note); raises `BandlimitError` at the bad field."""
    file = SourceFile(path, text)
    verts: list[tuple[float, float, float]] = []
    texcoords: list[tuple[float, float]] = []
    normals: list[tuple[float, float, float]] = []
    faces: list[tuple[int, int, int, list[tuple[int, int, int | None]]]] = []  # line, col, ...

    def numbers(fields: list[tuple[int, str]], lineno: int, least: int, most: int,
                what: str) -> list[float]:
        values = fields[1:]
        if not least <= len(values) <= most:
            count = f"{least} to {most}" if least != most else str(least)
            raise _error(file, lineno, fields[0][0], len(fields[0][1]),
                         f"'{what}' takes {count} numbers, not {len(values)}")
        out = []
        for col, word in values:
            try:
                value = float(word)
            except ValueError:
                raise _error(file, lineno, col, len(word),
                             f"'{word}' is not a number") from None
            if not math.isfinite(value):
                raise _error(file, lineno, col, len(word), f"'{word}' is not a finite number")
            out.append(value)
        return out

    for lineno, raw in enumerate(text.split("\n"), start=1):
        line = raw.split("#", 1)[0].rstrip("\r")
        fields = _fields(line)
        if not fields:
            continue
        col0, key = fields[0]
        if key == "v":
            x, y, z, *_ = numbers(fields, lineno, 3, 4, "v")
            verts.append((x, y, z))
        elif key == "vt":
            u, v, *_ = numbers(fields, lineno, 2, 3, "vt")
            texcoords.append((u, v))
        elif key == "vn":
            x, y, z = numbers(fields, lineno, 3, 3, "vn")
            normals.append((x, y, z))
        elif key == "f":
            if len(fields) < 4:
                raise _error(file, lineno, col0, len(line.strip()),
                             f"a face needs at least 3 corners, not {len(fields) - 1}")
            corners = []
            for col, word in fields[1:]:
                corners.append(_corner(file, lineno, col, word,
                                       (len(verts), len(texcoords), len(normals))))
            faces.append((lineno, col0, len(line.strip()), corners))
        elif key not in _IGNORED:
            raise _error(file, lineno, col0, len(key), f"unknown OBJ statement '{key}'")
    if not faces:
        raise BandlimitError([Diagnostic("the mesh has no faces", path=path, hint=_HINT)])
    return _assemble(verts, texcoords, normals, faces, file)


def _corner(file: SourceFile, lineno: int, col: int, word: str,
            counts: tuple[int, int, int]) -> tuple[int, int, int | None]:
    """One face corner `v/vt[/vn]` as zero-based indices (checked against what is defined)."""
    parts = word.split("/")
    if len(parts) < 2 or not parts[1]:
        raise _error(file, lineno, col, len(word),
                     f"the corner '{word}' has no texture coordinate (v/vt or v/vt/vn)")
    if len(parts) > 3:
        raise _error(file, lineno, col, len(word), f"'{word}' is not a face corner")
    out: list[int | None] = []
    for k, (part, count, what) in enumerate(zip(parts, counts, ("v", "vt", "vn"), strict=False)):
        if k == 2 and not part:
            out.append(None)
            continue
        try:
            index = int(part)
        except ValueError:
            raise _error(file, lineno, col, len(word),
                         f"'{part}' in '{word}' is not an index") from None
        resolved = index - 1 if index > 0 else count + index
        if index == 0 or not 0 <= resolved < count:
            raise _error(file, lineno, col, len(word),
                         f"'{word}': {what} index {index} is out of range "
                         f"({count} {what} defined so far)")
        out.append(resolved)
    v, t = out[0], out[1]
    assert v is not None and t is not None
    return v, t, out[2] if len(out) > 2 else None


def _assemble(verts: list[tuple[float, float, float]], texcoords: list[tuple[float, float]],
              normals: list[tuple[float, float, float]],
              faces: list[tuple[int, int, int, list[tuple[int, int, int | None]]]],
              file: SourceFile) -> Mesh:
    """Fan-triangulate, fill in missing normals, drop zero-area triangles, normalise."""
    V, VT = np.asarray(verts, np.float64), np.asarray(texcoords, np.float64)
    VN = np.asarray(normals, np.float64).reshape(-1, 3)
    tri_v, tri_t, tri_n = [], [], []
    for lineno, col, width, corners in faces:
        given = [c[2] is not None for c in corners]
        if any(given) and not all(given):
            raise _error(file, lineno, col, width,
                         "a face gives normals for some corners and not others")
        for k in range(1, len(corners) - 1):
            trio = (corners[0], corners[k], corners[k + 1])
            tri_v.append([c[0] for c in trio])
            tri_t.append([c[1] for c in trio])
            tri_n.append([c[2] if c[2] is not None else -1 for c in trio])
    iv, it, inn = np.asarray(tri_v), np.asarray(tri_t), np.asarray(tri_n)
    P = V[iv]  # (T, 3, 3)
    cross = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    area2 = np.linalg.norm(cross, axis=1)
    scale_len = float(np.ptp(V, axis=0).max()) or 1.0
    keep = area2 > 1e-12 * scale_len * scale_len
    if not keep.any():
        raise BandlimitError([Diagnostic("every face of the mesh has zero area",
                                         path=file.path, hint=_HINT)])
    # per-position normals where the file gives none: area-weighted face normals (|cross| is
    # twice the area, so the unnormalised cross product is the weighted term)
    smooth = np.zeros_like(V)
    for k in range(3):
        np.add.at(smooth, iv[keep, k], cross[keep])
    smooth /= np.maximum(np.linalg.norm(smooth, axis=1, keepdims=True), 1e-30)
    N = np.where((inn >= 0)[..., None], VN[np.maximum(inn, 0)] if len(VN) else 0.0, smooth[iv])
    N /= np.maximum(np.linalg.norm(N, axis=-1, keepdims=True), 1e-30)
    P, T, N = P[keep], VT[it][keep], N[keep]
    used = P.reshape(-1, 3)
    centre = 0.5 * (used.min(axis=0) + used.max(axis=0))
    radius = float(np.linalg.norm(used - centre, axis=1).max())
    P = (P - centre) / radius
    return Mesh(P.astype(np.float32), T.astype(np.float32), N.astype(np.float32))


def shipped_mesh(name: str) -> str | None:
    """The path of a mesh shipped in `bandlimit/shaders/meshes/` by file name, or None."""
    path = Path(str(resources.files("bandlimit.shaders").joinpath("meshes", name)))
    return str(path) if path.name == name and path.is_file() else None


@functools.lru_cache(maxsize=8)
def _load(path: str, mtime_ns: int, size: int) -> Mesh:
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError as exc:
        raise BandlimitError([Diagnostic(f"cannot read the mesh: {exc.strerror}",
                                         path=path)]) from exc
    return read_obj(text, path)


def load_mesh(path: str) -> Mesh:
    """The mesh in an OBJ file (parsed once per content: cached on its time and size)."""
    try:
        st = os.stat(path)
    except OSError as exc:
        raise BandlimitError([Diagnostic(f"cannot read the mesh: {exc.strerror}",
                                         path=path)]) from exc
    if st.st_size > MAX_MESH_BYTES:
        raise BandlimitError([Diagnostic(
            f"the mesh file is {st.st_size >> 20} MiB, more than {MAX_MESH_BYTES >> 20} MiB",
            path=path, hint="decimate it: the renderer draws every triangle per sample")])
    return _load(path, st.st_mtime_ns, st.st_size)


# --- drawing ---------------------------------------------------------------------------------

# (attribute, components): the vertex's own position, then the triangle's corners, uvs and
# normals (the same on all three of its vertices, `flat` out)
_ATTRIBUTES = (("in_pos", 3), ("in_va", 3), ("in_vb", 3), ("in_vc", 3), ("in_ta", 2),
               ("in_tb", 2), ("in_tc", 2), ("in_na", 3), ("in_nb", 3), ("in_nc", 3))

VERTEX_SHADER = """#version 330
uniform mat4 blr_projection;
in vec3 in_pos;
in vec3 in_va; in vec3 in_vb; in vec3 in_vc;
in vec2 in_ta; in vec2 in_tb; in vec2 in_tc;
in vec3 in_na; in vec3 in_nb; in vec3 in_nc;
flat out vec3 blr_va; flat out vec3 blr_vb; flat out vec3 blr_vc;
flat out vec2 blr_ta; flat out vec2 blr_tb; flat out vec2 blr_tc;
flat out vec3 blr_na; flat out vec3 blr_nb; flat out vec3 blr_nc;
void main() {
    blr_va = in_va; blr_vb = in_vb; blr_vc = in_vc;
    blr_ta = in_ta; blr_tb = in_tb; blr_tc = in_tc;
    blr_na = in_na; blr_nb = in_nb; blr_nc = in_nc;
    gl_Position = blr_projection * vec4(in_pos, 1.0);
}
"""

# Adds a scratch target's pixels (one jittered sample, weighted) into the accumulation target.
_ADD_SHADER = """#version 330
uniform sampler2D blr_scratch;
layout(location = 0) out vec4 blr_color;
void main() { blr_color = texelFetch(blr_scratch, ivec2(gl_FragCoord.xy), 0); }
"""


def vertex_data(mesh: Mesh) -> np.ndarray:
    """The interleaved vertex buffer: (3T, 27) float32 in `_ATTRIBUTES` order."""
    T = mesh.triangles
    per_triangle = np.concatenate([mesh.positions.reshape(T, 9), mesh.uvs.reshape(T, 6),
                                   mesh.normals.reshape(T, 9)], axis=1)
    own = mesh.positions.reshape(3 * T, 3)
    return np.ascontiguousarray(
        np.concatenate([own, np.repeat(per_triangle, 3, axis=0)], axis=1), dtype=np.float32)


def compile_mesh(fragment_source: str, mesh: Mesh, ctx: moderngl.Context | None = None
                 ) -> QuadProgram:
    """`fragment_source` drawn over `mesh`'s triangles (the `QuadProgram` a wrapper holds)."""
    ctx = ctx or gl_context()
    try:
        program = ctx.program(vertex_shader=VERTEX_SHADER, fragment_shader=fragment_source)
    except moderngl.Error as exc:
        raise ShaderCompileError(f"{exc}\n--- fragment shader ---\n{fragment_source}") from exc
    vbo = ctx.buffer(vertex_data(mesh).tobytes())
    layout = " ".join(f"{n}f" for _, n in _ATTRIBUTES)
    # attributes the fragment stage does not read are optimised away: skip them
    vao = ctx.vertex_array(program, [(vbo, layout, *(name for name, _ in _ATTRIBUTES))],
                           skip_errors=True)
    return QuadProgram(program, vao)


def projection(camera: Camera, width: int, height: int, jitter: tuple[float, float] = (0.0, 0.0)
               ) -> np.ndarray:
    """The (4, 4) clip-space matrix of `camera` (float64, row-major) that shifts every window
    position by `jitter` pixels; its near and far planes bracket the unit ball (the mesh)."""
    eye = np.asarray(camera.eye, np.float64)
    M = np.column_stack([camera.dirdx, camera.dirdy, camera.dir0]).astype(np.float64)
    Minv = np.linalg.inv(M)
    forward_distance = float(np.linalg.norm(eye))  # the eye's distance from the unit ball's centre
    near = max(forward_distance - 1.05, 1e-3 * (forward_distance + 1.05))
    far = forward_distance + 1.05
    ox, oy = jitter
    rows = np.zeros((4, 3))
    rows[0] = 2.0 / width * Minv[0] + (2.0 * ox / width - 1.0) * Minv[2]
    rows[1] = 2.0 / height * Minv[1] + (2.0 * oy / height - 1.0) * Minv[2]
    rows[2] = (far + near) / (far - near) * Minv[2]
    rows[3] = Minv[2]
    out = np.zeros((4, 4))
    out[:, :3] = rows
    out[:, 3] = -rows @ eye
    out[2, 3] -= 2.0 * far * near / (far - near)
    return out


def set_projection(quad: QuadProgram, view: View, width: int, height: int,
                   jitter: tuple[float, float]) -> None:
    matrix = projection(view.camera(width, height), width, height, jitter)
    member = quad.program["blr_projection"]
    assert isinstance(member, moderngl.Uniform)
    member.write(matrix.T.astype("f4").tobytes())  # GLSL matrices are column-major


@dataclass
class MeshTargets:
    """A scratch RGBA32F target with a depth buffer (one sample) and the full-screen program
    that adds it into an accumulation target."""

    scratch: FloatTarget
    texture: moderngl.Texture
    add: QuadProgram


def mesh_targets(width: int, height: int, ctx: moderngl.Context | None = None) -> MeshTargets:
    ctx = ctx or gl_context()
    tex = ctx.texture((width, height), 4, dtype="f4")
    depth = ctx.depth_renderbuffer((width, height))
    fbo = ctx.framebuffer(color_attachments=[tex], depth_attachment=depth)
    return MeshTargets(FloatTarget(fbo, width, height), tex, compile_quad(_ADD_SHADER, ctx))


def draw_sample(quad: QuadProgram, targets: MeshTargets, accumulate: FloatTarget) -> None:
    """One sample: the mesh, depth-tested, into the scratch target; then added to `accumulate`."""
    ctx = quad.program.ctx
    scratch = targets.scratch
    scratch.fbo.use()
    ctx.viewport = (0, 0, scratch.width, scratch.height)
    scratch.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
    ctx.disable(moderngl.BLEND)
    ctx.enable(moderngl.DEPTH_TEST)
    ctx.depth_func = "<"
    quad.vao.render(moderngl.TRIANGLES)
    ctx.disable(moderngl.DEPTH_TEST)
    accumulate.fbo.use()
    ctx.viewport = (0, 0, accumulate.width, accumulate.height)
    ctx.enable(moderngl.BLEND)
    ctx.blend_func = moderngl.ONE, moderngl.ONE
    ctx.blend_equation = moderngl.FUNC_ADD, moderngl.FUNC_ADD
    targets.texture.use(location=0)
    member = targets.add.program["blr_scratch"]
    assert isinstance(member, moderngl.Uniform)
    member.value = 0
    targets.add.vao.render(moderngl.TRIANGLES)
    ctx.disable(moderngl.BLEND)
