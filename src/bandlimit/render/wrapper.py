"""Wrap a shader in shade form into a full-screen fragment program that renders the plane.

The user's text defines `T shade(vec2 p)` (the original) or `T shade_bl(vec2 p, vec2 dpdx,
vec2 dpdy)` (compiled output), T one of float/vec3/vec4. The wrapper adds the camera
uniforms, computes `p` per screen position by ray–plane intersection (and, for `shade_bl`,
dpdx/dpdy analytically: the Jacobian of the intersection, see `scene`), turns the return
type into RGB by overloads, and declares Shadertoy's uniforms that the text uses without
declaring (and sets glslCanvas' u_resolution, u_time, u_mouse where declared); a `main()`
in the text is renamed out of the way. An entry over other inputs (`shade(vec3 p)`, a drop-in
reading varyings) gets each argument from the plane by its role (`bandlimit.inputs`), and
three.js's injected uniforms, where read, are declared (`cameraPosition` is the eye). A
screen-space shader (one that reads `u_resolution` or `iResolution`) gets `p` in pixels of a
fixed 512² screen and that screen as its resolution, so one screen is one unit of the plane
(docs/measurement.md). Every wrapper identifier has the prefix `blr_`, which neither users nor
the compiler's `bl_` helpers use. The user's text follows `#line 1`, so driver messages point
at its own lines. On another geometry (a sphere, ...) `p` is the object's uv and its functions
come from `render/geometry.py`.
"""

from __future__ import annotations

import re
import struct
from collections.abc import Mapping
from dataclasses import dataclass

import moderngl
import numpy as np

from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.inputs import SURFACE_RECORD, THREE_FRAGMENT_UNIFORMS, binding, unbound_hint
from bandlimit.render.geometry import surface_glsl
from bandlimit.render.mesh import compile_mesh, load_mesh
from bandlimit.render.quad import QuadProgram, UniformValue, compile_quad
from bandlimit.render.scene import GeometryName, View, is_mesh
from bandlimit.shadertoy import CHANNELS, INPUTS, still_frame
from bandlimit.sources import CLASSIC, SCREEN_RESOLUTION, entry_inputs, entry_kind, screen_space

_SAMPLER_2D = 0x8B5E
# GL_SAMPLER_1D, _3D, _CUBE, _1D_SHADOW, _2D_SHADOW: reported as unsupported
_OTHER_SAMPLERS = frozenset({0x8B5D, 0x8B5F, 0x8B60, 0x8B61, 0x8B62})

_PRELUDE = """#version 330
uniform vec3 blr_eye;
uniform vec3 blr_dir0;
uniform vec3 blr_dirdx;
uniform vec3 blr_dirdy;
layout(location = 0) out vec4 blr_color;
"""

# Source string 1 marks the wrapper's own lines in driver messages.
_POSTLUDE = """
#line 1 1
vec3 blr_rgb(float v) { return vec3(v); }
vec3 blr_rgb(vec3 v) { return v; }
vec3 blr_rgb(vec4 v) { return v.rgb; }

vec3 blr_ray(vec2 s) { return blr_dir0 + s.x * blr_dirdx + s.y * blr_dirdy; }
"""  # then the surface's functions (`geometry.surface_glsl`: blr_plane_ray, ...)

# blr_eval_ray(d): the shader's colour where ray d meets the plane; the sampling loops step
# rays rather than screen positions (d is affine in s), which saves work per sample. A
# screen-space shader sees p in pixels of a SCREEN_RESOLUTION² screen (`sources.screen_space`):
# its coordinate and footprint are scaled alike, so every method draws the same picture.
_EVAL = {
    "shade": "vec3 blr_eval_ray(vec3 d) {{ return blr_rgb(shade({scale}blr_plane_ray(d))); }}\n",
    "shade_bl": """vec3 blr_eval_ray(vec3 d) {{
    vec2 p, dpdx, dpdy;
    blr_plane_jacobian_ray(d, p, dpdx, dpdy);
    return blr_rgb(shade_bl({scale}p, {scale}dpdx, {scale}dpdy));
}}
""",
}

_VERSION_RE = re.compile(r"^[ \t]*#[ \t]*version\b.*$", re.MULTILINE)
# A drop-in's own `in`/`varying` globals become plain private globals (the wrapper's vertex
# stage writes none; its entry gets every input as an argument), on the same line.
_INPUT_DECLARATION = re.compile(
    r"^([ \t]*)(?:(?:flat|smooth|noperspective|centroid)[ \t]+)*(?:in|varying)[ \t]+"
    r"(?:(?:highp|mediump|lowp)[ \t]+)?(\w+[ \t]+\w+[ \t]*;)", re.MULTILINE)
# ... and a drop-in that writes gl_FragColor (three.js form) writes a private global instead.
_FRAG_COLOR = "vec4 blr_FragColor;\n#define gl_FragColor blr_FragColor\n"


def _host_declarations(user: str) -> str:
    """What three.js supplies a drop-in `ShaderMaterial` text: its fragment uniforms where the
    text reads them undeclared, and a place for gl_FragColor."""
    declared = _declared_uniforms(user)
    lines = [f"uniform {t} {name};\n" for name, t in THREE_FRAGMENT_UNIFORMS.items()
             if name not in declared and re.search(rf"\b{name}\b", user)]
    return "".join(lines) + (_FRAG_COLOR if re.search(r"\bgl_FragColor\b", user) else "")


def eval_function(source: str, scale: str, scene: str = "plane") -> str:
    """`blr_eval_ray` for `source`'s entry point: the classic `shade(vec2 p)` and
    `shade_bl(p, dpdx, dpdy)` as `_EVAL` writes them; an entry over other inputs (`shade(vec3
    p)`, a drop-in's varyings) with each argument bound by its role on `scene`."""
    kind = entry_kind(source)
    params = entry_inputs(source)
    if tuple(p.type for p in params) == CLASSIC[kind]:
        return _EVAL[kind].format(scale=scale)
    explicit = kind == "shade_bl"
    spatial, held = (params[0], params[3:]) if explicit else (params[0], params[1:])
    bound = [(p, binding(p.name, p.type, scene)) for p in (spatial, *held)]
    missing = [p for p, b in bound if b is None]
    if missing:
        raise BandlimitError([Diagnostic(
            f"the input '{p.type} {p.name}' of {kind} has no value on the {scene}",
            path="<render>", hint=unbound_hint(scene)) for p in missing])
    first = bound[0][1]
    assert first is not None
    args = [first.value, *((first.dx, first.dy) if explicit else ())]
    args += [b.value for _, b in bound[1:] if b is not None]
    if scene != "plane":  # every binding reads the surface record (`inputs.OBJECT`)
        frame = f"    blr_Surface {SURFACE_RECORD} = blr_surface(d);\n"
    elif explicit:
        frame = ("    vec2 p, dpdx, dpdy;\n    blr_plane_jacobian_ray(d, p, dpdx, dpdy);\n"
                 f"    p = {scale}p;\n    dpdx = {scale}dpdx;\n    dpdy = {scale}dpdy;\n")
    else:
        frame = f"    vec2 p = {scale}blr_plane_ray(d);\n"
    return (f"vec3 blr_eval_ray(vec3 d) {{\n{frame}"
            f"    return blr_rgb({kind}({', '.join(args)}));\n}}\n")


def _declared_uniforms(source: str) -> set[str]:
    names: set[str] = set()
    for m in re.finditer(r"\buniform\s+(?:\w+\s+)*?\w+\s+([^;]+);", source):
        names.update(re.findall(r"\b([A-Za-z_]\w*)\s*(?:\[[^\]]*\])?\s*(?:,|$)", m.group(1)))
    return names


def implicit_declarations(source: str, clock: str | None = None) -> str:
    """Declarations of the Shadertoy inputs `source` uses but does not declare (but `clock`)."""
    declared = _declared_uniforms(source)
    lines = [i.declaration(name) for name, i in INPUTS.items()
             if name not in declared and name != clock and re.search(rf"\b{name}\b", source)]
    return "\n".join(lines) + ("\n" if lines else "")


def time_sampled(user: str, clock: str) -> tuple[str, str]:
    """`user` with its uniform `clock` (a time uniform) turned into the private global
    `blr_time`, which a time-sampling `main` sets per sample (`blr_t0 + offset`), and the
    declarations that go before it. The declaration is blanked in place (line count kept)."""
    pattern = re.compile(rf"^([ \t]*)uniform[ \t]+(?:(?:highp|mediump|lowp)[ \t]+)?float[ \t]+"
                         rf"{clock}[ \t]*;", re.MULTILINE)
    user = pattern.sub(r"\1", user)
    if clock in _declared_uniforms(user):  # declared in a list with others: no simple edit
        raise BandlimitError([Diagnostic(
            f"cannot sample the time uniform '{clock}' over a shutter: it is declared together "
            "with other uniforms", path="<render>",
            hint=f"declare it on its own line: uniform float {clock};")])
    return user, f"uniform float blr_t0;\nfloat blr_time;\n#define {clock} blr_time\n"


def fragment_program(source: str, main: str, decls: str = "",
                     geometry: GeometryName = "plane", clock: str | None = None) -> str:
    """The complete fragment shader: prelude, `decls`, the user's text, helpers, `main`; p
    and its derivatives on `geometry` (`render/geometry.py`); `clock`, a time uniform that
    `main` sets per sample (`time_sampled`)."""
    user = _VERSION_RE.sub("", source)  # the wrapper's own #version comes first; line count kept
    scale = f"{SCREEN_RESOLUTION:.1f} * " if screen_space(user) else ""
    user, inputs = _INPUT_DECLARATION.subn(r"\1\2", user)
    frag_color = _host_declarations(user) if inputs else ""
    if clock is not None:
        user, timed = time_sampled(user, clock)
        decls += timed
    # Compiled output may keep the input's own `main()` beside shade_bl: renamed, it is unused.
    return (_PRELUDE + decls + implicit_declarations(user, clock) + frag_color
            + "#define main blr_user_main\n"
            + "#line 1 0\n" + user + "\n#undef main\n" + _POSTLUDE + surface_glsl(geometry)
            + eval_function(user, scale, "mesh" if is_mesh(geometry) else geometry)
            + "vec3 blr_eval(vec2 s) { return blr_eval_ray(blr_ray(s)); }\n" + main)


def camera_uniforms(view: View, width: int, height: int) -> dict[str, UniformValue]:
    cam = view.camera(width, height)
    return {"blr_eye": cam.eye, "blr_dir0": cam.dir0, "blr_dirdx": cam.dirdx,
            "blr_dirdy": cam.dirdy}


def shadertoy_uniforms(width: int, height: int) -> dict[str, UniformValue]:
    """Shadertoy's inputs in a still frame (textures and their sizes are bound per render)."""
    return dict(still_frame(width, height))


def upload_texture(ctx: moderngl.Context, image: np.ndarray) -> moderngl.Texture:
    """An RGBA image (rows top to bottom, uint8 or float) as a mipmapped, trilinear, repeating
    texture; flipped so that texture coordinate y = 0 is the image's bottom row."""
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 4:
        raise ValueError(f"a texture must be an (height, width, 4) RGBA array, not {image.shape}")
    data = np.ascontiguousarray(image[::-1])
    dtype = "f1" if data.dtype == np.uint8 else "f4"
    if dtype == "f4":
        data = data.astype(np.float32)
    tex = ctx.texture((data.shape[1], data.shape[0]), 4, data.tobytes(), dtype=dtype)
    tex.build_mipmaps()
    tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
    tex.repeat_x = tex.repeat_y = True
    return tex


@dataclass
class WrappedProgram:
    """A compiled wrapper with its user uniforms and textures bound; reused across views."""

    quad: QuadProgram
    textures: dict[str, moderngl.Texture]
    first_unit: int  # user textures use units first_unit, first_unit + 1, ...
    screen: bool = False  # a screen-space shader: the resolution uniforms are the fixed screen's

    def bind(self, view: View, width: int, height: int,
             uniforms: Mapping[str, UniformValue] | None = None) -> None:
        """Set camera, Shadertoy defaults and user values (user values win); bind textures."""
        screen = (int(SCREEN_RESOLUTION),) * 2 if self.screen else (width, height)
        values: dict[str, UniformValue] = shadertoy_uniforms(*screen)
        resolutions = np.zeros((4, 3), dtype=np.float32)
        for unit, (name, tex) in enumerate(self.textures.items(), start=self.first_unit):
            tex.use(location=unit)
            values[name] = unit
            if name in CHANNELS:
                resolutions[CHANNELS.index(name)] = (tex.width, tex.height, 1.0)
        values["iChannelResolution"] = resolutions
        values.update(self._canvas_defaults(*screen))
        values.update(camera_uniforms(view, width, height))
        if "cameraPosition" in self.quad.program:  # three.js's, for a material on our plane
            values["cameraPosition"] = values["blr_eye"]
        self.quad.set_uniforms(values)
        for name, value in (uniforms or {}).items():  # one by one, to name a bad value
            try:
                self.quad.set_uniforms({name: value})
            except (struct.error, TypeError, ValueError, moderngl.Error) as exc:
                raise BandlimitError([Diagnostic(
                    f"cannot set uniform {name} to {value!r}: {exc}", path="<render>",
                    hint="give as many numbers as the uniform has components, "
                         "integers for int types")]) from exc

    def _canvas_defaults(self, width: int, height: int) -> dict[str, UniformValue]:
        """glslCanvas / Book of Shaders inputs, where declared: u_resolution (vec2 or vec3),
        u_time = 0, u_mouse = 0."""
        program = self.quad.program
        values: dict[str, UniformValue] = {}
        if "u_resolution" in program:
            dims = getattr(program["u_resolution"], "dimension", 2)
            values["u_resolution"] = (float(width), float(height), 1.0)[:max(2, min(3, dims))]
        if "u_time" in program:
            values["u_time"] = 0.0
        if "u_mouse" in program:
            values["u_mouse"] = (0.0,) * max(2, min(4, getattr(program["u_mouse"], "dimension", 2)))
        return values


def samplers(quad: QuadProgram) -> dict[str, bool]:
    """The user's sampler uniforms that the compiled program reads: name -> is a sampler2D."""
    found = {}
    for name in quad.program:
        member = quad.program[name]
        if not isinstance(member, moderngl.Uniform) or name.startswith("blr_"):
            continue
        gl_type = member.gl_type  # type: ignore[attr-defined]  # moderngl's stubs omit it
        if gl_type in _OTHER_SAMPLERS | {_SAMPLER_2D}:
            found[name] = gl_type == _SAMPLER_2D
    return found


def wrap(source: str, main: str, decls: str = "", textures: Mapping[str, np.ndarray] | None = None,
         first_unit: int = 1, ctx: moderngl.Context | None = None,
         geometry: GeometryName = "plane", clock: str | None = None) -> WrappedProgram:
    """Compile `source` wrapped around `main` (on `geometry`; `clock` sampled per sample) and
    upload its textures; every sampler the shader reads needs one (an unbound sampler would
    read whatever is bound)."""
    fragment = fragment_program(source, main, decls, geometry, clock)
    quad = (compile_mesh(fragment, load_mesh(geometry), ctx) if is_mesh(geometry)
            else compile_quad(fragment, ctx))
    used = samplers(quad)
    unsupported = [name for name, is_2d in used.items() if not is_2d]
    if unsupported:
        raise BandlimitError([Diagnostic(
            f"{', '.join(unsupported)}: only sampler2D textures can be rendered", path="<render>")])
    missing = [name for name in used if name not in (textures or {})]
    if missing:
        raise BandlimitError([Diagnostic(
            f"the shader samples {', '.join(missing)} but no texture was given for it",
            path="<render>",
            hint="give an RGBA image per sampler (CLI: --texture NAME=image.png)")])
    uploaded = {name: upload_texture(quad.program.ctx, image)
                for name, image in (textures or {}).items()}
    return WrappedProgram(quad, uploaded, first_unit, screen_space(_VERSION_RE.sub("", source)))
