"""Hardware `dFdx(p)`, `dFdy(p)` beside the wrapper's analytic dpdx/dpdy, for the agreement check.

Hardware derivatives are differences over the two pixels of a 2×2 quad's row (dFdx) or column
(dFdy) — llvmpipe computes them per row and column, as fine derivatives. Such a difference is
the derivative at the *midpoint* of the pair (to second order), so the analytic Jacobian is
evaluated there. Near the horizon p(s) is strongly projective, and even at the midpoint a
one-pixel difference differs from the derivative by ≈ 1/(4u²) relative, u the distance to the
horizon in pixels: 3e-3 in the top rows of the default scene. `step` < 1 makes the hardware
difference span `step` pixels instead (p is evaluated at `m + step·(s − m)`, m the midpoint)
and divides it out, which shrinks that truncation error by `step²`.
"""

from __future__ import annotations

import moderngl
import numpy as np

from bandlimit.render.quad import draw, float_target
from bandlimit.render.scene import View
from bandlimit.render.wrapper import wrap

_SOURCE = "vec3 shade(vec2 p) { return vec3(0.0); }\n"  # the check renders no user shader

_DECLS = "uniform float blr_step;\nuniform int blr_analytic;\n"

_MAIN = """
void main() {
    vec2 s = gl_FragCoord.xy;
    vec2 mid = floor(s * 0.5) * 2.0 + 1.0;  // the centre of this pixel's 2x2 quad
    vec2 sx = vec2(mid.x, s.y), sy = vec2(s.x, mid.y);
    if (blr_analytic != 0) {
        vec2 p, dpdx, dpdy, unused;
        blr_plane_jacobian(sx, p, dpdx, unused);
        blr_plane_jacobian(sy, p, unused, dpdy);
        blr_color = vec4(dpdx, dpdy);
    } else {
        vec2 px = blr_plane(vec2(mid.x + blr_step * (s.x - mid.x), s.y));
        vec2 py = blr_plane(vec2(s.x, mid.y + blr_step * (s.y - mid.y)));
        blr_color = vec4(dFdx(px), dFdy(py)) / blr_step;
    }
}
"""


def derivative_images(view: View, width: int, height: int, step: float = 1.0,
                      ctx: moderngl.Context | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(hardware, analytic), each (height, width, 4) float32 = (dpdx.xy, dpdy.xy) per pixel,
    row 0 at the bottom, both for the pixel pair's midpoint. `step = 1` is plain `dFdx(p)`."""
    program = wrap(_SOURCE, _MAIN, _DECLS, ctx=ctx)
    target = float_target(width, height, program.quad.program.ctx)
    out = []
    for analytic in (0, 1):
        program.bind(view, width, height, {"blr_step": float(step), "blr_analytic": analytic})
        target.fbo.clear(0.0, 0.0, 0.0, 0.0)
        draw(program.quad, target)
        out.append(target.read())
    return out[0], out[1]
