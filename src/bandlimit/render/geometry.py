"""The surfaces a shader is drawn on, as GLSL: intersection, attributes, analytic derivatives.

Every surface is implicit, F(P) = 0, and hit by the ray P(t) = eye + t·d(s) whose direction
is affine in the window position s (`scene`). Its attributes at a pixel, with their screen
derivatives, are a lookup in `blr_Surface` (what a varying binds to):

- `uv`: the 2D texture coordinate, the shader's `p` on every geometry but the plane's, where
  `p = P.xy` as before;
- `position`: the hit point P (world units);
- `normal`: unit, facing the eye (a surface seen from inside shows its inside).

Derivatives follow from F alone, with g = ∇F(P) and H its Hessian. Moving s along axis i
moves P within the surface: ∂P/∂s_i = t·(d_i − (g·d_i / g·d)·d) with d_i = ∂d/∂s_i (the
plane's formula, g = e_z). Then ∂uv/∂s_i = J_uv(P)·∂P/∂s_i and, for n = ±g/|g|,
∂n/∂s_i = ±(I − n nᵀ)·H·∂P/∂s_i / |g|.

The objects (all centred at the origin, axis z; longitudes φ = atan(y, x)):

- `sphere`: radius 1; uv = (24·φ/2π, 12·θ/π) with θ the colatitude: 24 periods around, 12
  from pole to pole, squares near the equator.
- `hyperboloid`: one sheet, x² + y² − z² = 0.6², cut at |z| ≤ 1.2 (open at both ends: the
  inside shows through); uv = (16·φ/2π, 4·z), about 10 periods along its height. (Yang &
  Barnes' "hyperboloid1" is a saddle y = (z² − x²)/900: see /work/shared/reference.)
- `torus`: tube radius 0.4 around a circle of radius 1; uv = (24·φ/2π, 8·ψ/2π), ψ the angle
  around the tube. Its quartic is solved in closed form (Ferrari, from the ray's entry into
  the bounding sphere so the coefficients stay small) and polished by Newton steps.

- a triangle mesh (`MESH`, for `render/mesh.py`'s rasterisation): each fragment's surface is
  its triangle's plane, uv interpolated linearly on it, the normal from the corners'.

A ray that misses sets the global `blr_hit` false; its attributes are finite but meaningless
(the closest approach to the centre), and the sampling loops drop such samples (coverage).
"""

from __future__ import annotations

from bandlimit.render.scene import GEOMETRIES, GeometryName, is_mesh

# The plane: today's functions, unchanged, so that plane programs render byte-identically.
PLANE = """
// A sample beyond the horizon (possible only at reduced resolutions, where the horizon is
// fewer pixels above the image) sees the plane at the horizon instead of the sky.
float blr_distance(vec3 d) { return -blr_eye.z / min(d.z, -1e-4); }

vec2 blr_plane_ray(vec3 d) { return blr_eye.xy + blr_distance(d) * d.xy; }
vec2 blr_plane(vec2 s) { return blr_plane_ray(blr_ray(s)); }

// p and its screen derivatives along ray d: dP/ds_i = t (dd/ds_i - (dd_z/ds_i / d_z) d).
void blr_plane_jacobian_ray(vec3 d, out vec2 p, out vec2 dpdx, out vec2 dpdy) {
    float t = blr_distance(d);
    p = blr_plane_ray(d);
    dpdx = t * (blr_dirdx.xy - (blr_dirdx.z / d.z) * d.xy);
    dpdy = t * (blr_dirdy.xy - (blr_dirdy.z / d.z) * d.xy);
}

void blr_plane_jacobian(vec2 s, out vec2 p, out vec2 dpdx, out vec2 dpdy) {
    blr_plane_jacobian_ray(blr_ray(s), p, dpdx, dpdy);
}
"""

SURFACE_STRUCT = """
struct blr_Surface {
    vec2 uv; vec2 duvdx; vec2 duvdy;
    vec3 position; vec3 dpositiondx; vec3 dpositiondy;
    vec3 normal; vec3 dnormaldx; vec3 dnormaldy;
};
bool blr_hit = true;  // whether the last ray looked up met the surface
"""

# attribute -> (GLSL type, the blr_Surface fields of its value, d/dx and d/dy): what a varying
# (`vUv`, `vPosition`, `vNormal`) binds to, on every geometry alike
ATTRIBUTES: dict[str, tuple[str, str, str, str]] = {
    "uv": ("vec2", "uv", "duvdx", "duvdy"),
    "position": ("vec3", "position", "dpositiondx", "dpositiondy"),
    "normal": ("vec3", "normal", "dnormaldx", "dnormaldy"),
}

# The plane's attributes (it is never missed): uv = P.xy, a constant normal.
PLANE_SURFACE = """
blr_Surface blr_surface(vec3 d) {
    blr_Surface a;
    blr_plane_jacobian_ray(d, a.uv, a.duvdx, a.duvdy);
    a.position = vec3(a.uv, 0.0);
    a.dpositiondx = vec3(a.duvdx, 0.0);
    a.dpositiondy = vec3(a.duvdy, 0.0);
    a.normal = vec3(0.0, 0.0, 1.0);
    a.dnormaldx = a.dnormaldy = vec3(0.0);
    return a;
}
"""

# Shared by the objects: the longitude φ = atan(y, x) and its gradient.
_LONGITUDE = """
const float BLR_TAU = 6.28318530717958648;
vec3 blr_longitude_gradient(vec3 P) {
    return vec3(-P.y, P.x, 0.0) / max(dot(P.xy, P.xy), 1e-12);
}
// the roots of a t² + 2 b t + c = 0, smaller first; (-1, -1) where there are none
vec2 blr_quadratic_roots(float a, float b, float c) {
    float disc = b * b - a * c;
    if (disc < 0.0) return vec2(-1.0);
    float q = -(b + (b < 0.0 ? -1.0 : 1.0) * sqrt(disc));  // no cancellation
    vec2 r = vec2(q / a, c / q);
    return vec2(min(r.x, r.y), max(r.x, r.y));
}
"""

_SPHERE = """
float blr_geo_distance(vec3 e, vec3 d) {
    vec2 t = blr_quadratic_roots(dot(d, d), dot(e, d), dot(e, e) - 1.0);
    return t.x > 0.0 ? t.x : t.y;
}
vec3 blr_geo_gradient(vec3 P) { return 2.0 * P; }
mat3 blr_geo_hessian(vec3 P) { return mat3(2.0); }
vec2 blr_geo_uv(vec3 P) {
    return vec2(24.0 / BLR_TAU * atan(P.y, P.x), 12.0 / 3.14159265358979 * atan(length(P.xy), P.z));
}
// colatitude θ = atan(ρ, z): dθ = (x z dx + y z dy − ρ² dz) / (ρ r²)
mat3x2 blr_geo_uv_jacobian(vec3 P) {
    float rho = max(length(P.xy), 1e-6);
    vec3 dtheta = vec3(P.xy * P.z, -rho * rho) / (rho * dot(P, P));
    return transpose(mat2x3(24.0 / BLR_TAU * blr_longitude_gradient(P),
                            12.0 / 3.14159265358979 * dtheta));
}
"""

_HYPERBOLOID = """
const float BLR_WAIST = 0.6;
const float BLR_HALF_HEIGHT = 1.2;
const vec3 BLR_SIGNS = vec3(1.0, 1.0, -1.0);
float blr_geo_distance(vec3 e, vec3 d) {
    vec3 sd = BLR_SIGNS * d;
    vec2 t = blr_quadratic_roots(dot(d, sd), dot(e, sd), dot(e, BLR_SIGNS * e)
                                 - BLR_WAIST * BLR_WAIST);
    // the first root in front of the eye within the cut; the second may be the inside
    if (t.x > 0.0 && abs(e.z + t.x * d.z) <= BLR_HALF_HEIGHT) return t.x;
    if (t.y > 0.0 && abs(e.z + t.y * d.z) <= BLR_HALF_HEIGHT) return t.y;
    return -1.0;
}
vec3 blr_geo_gradient(vec3 P) { return 2.0 * BLR_SIGNS * P; }
mat3 blr_geo_hessian(vec3 P) { return mat3(2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, -2.0); }
vec2 blr_geo_uv(vec3 P) { return vec2(16.0 / BLR_TAU * atan(P.y, P.x), 4.0 * P.z); }
mat3x2 blr_geo_uv_jacobian(vec3 P) {
    return transpose(mat2x3(16.0 / BLR_TAU * blr_longitude_gradient(P), vec3(0.0, 0.0, 4.0)));
}
"""

_TORUS = """
const float BLR_MAJOR = 1.0;
const float BLR_MINOR = 0.4;
// The largest real root of m³ + a m² + b m + c: depressed, Cardano (the cube root taken of the
// sum without cancellation, the other from their product) or the cosine form; then Newton on
// the cubic itself, since m = z − a/3 may cancel.
float blr_cubic_largest(float a, float b, float c) {
    float p = b - a * a / 3.0, q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
    float h = 0.25 * q * q + p * p * p / 27.0;
    float z;
    if (h > 0.0) {
        float big = -0.5 * q - (q < 0.0 ? -1.0 : 1.0) * sqrt(h);
        float u = sign(big) * pow(abs(big), 1.0 / 3.0);
        z = u - p / (3.0 * (abs(u) > 1e-30 ? u : 1e-30));
    } else {
        float k = sqrt(max(-p / 3.0, 0.0));
        float c3 = clamp(-0.5 * q / max(k * k * k, 1e-30), -1.0, 1.0);
        z = 2.0 * k * cos(acos(c3) / 3.0);
    }
    float m = z - a / 3.0;
    for (int i = 0; i < 2; ++i) {
        float f = ((m + a) * m + b) * m + c, df = (3.0 * m + 2.0 * a) * m + b;
        m -= abs(df) > 1e-30 ? f / df : 0.0;
    }
    return m;
}
// y² + b y + c = 0: the smallest root above `lo`, else `best`
float blr_first_of(float b, float c, float lo, float best) {
    float disc = b * b - 4.0 * c;
    if (disc < 0.0) return best;
    float w = sqrt(disc);
    float r1 = 0.5 * (-b - w), r2 = 0.5 * (-b + w);
    if (r1 > lo && r1 < best) best = r1;
    if (r2 > lo && r2 < best) best = r2;
    return best;
}
// The smallest positive root of τ⁴ + k.x τ³ + k.y τ² + k.z τ + k.w (Ferrari), or -1.
float blr_quartic_first(vec4 k) {
    float a = k.x, sh = 0.25 * a;
    float p = k.y - 0.375 * a * a;
    float q = k.z - 0.5 * a * k.y + 0.125 * a * a * a;
    float r = k.w - 0.25 * a * k.z + a * a * k.y / 16.0 - 3.0 * a * a * a * a / 256.0;
    float m = max(blr_cubic_largest(p, 0.25 * p * p - r, -0.125 * q * q), 1e-12);
    float s = sqrt(2.0 * m), qs = q / (2.0 * s);
    float y = blr_first_of(-s, 0.5 * p + m + qs, sh, 1e30);
    y = blr_first_of(s, 0.5 * p + m - qs, sh, y);
    if (y >= 1e30) return -1.0;
    float tau = y - sh;
    for (int i = 0; i < 3; ++i) {  // Newton: float32 Ferrari's root, to float32 precision
        float f = (((tau + k.x) * tau + k.y) * tau + k.z) * tau + k.w;
        float df = ((4.0 * tau + 3.0 * k.x) * tau + 2.0 * k.y) * tau + k.z;
        tau -= f / (abs(df) > 1e-20 ? df : 1e-20);
    }
    return tau;
}
float blr_geo_distance(vec3 e, vec3 d) {
    float len = length(d);
    vec3 u = d / len;
    vec2 entry = blr_quadratic_roots(1.0, dot(e, u), dot(e, e) - pow(BLR_MAJOR + BLR_MINOR, 2.0));
    if (entry.y <= 0.0) return -1.0;
    float t0 = max(entry.x, 0.0);
    vec3 o = e + t0 * u;
    float R2 = BLR_MAJOR * BLR_MAJOR, b = dot(o, u);
    float kk = dot(o, o) + R2 - BLR_MINOR * BLR_MINOR;
    vec4 coef = vec4(4.0 * b, 4.0 * b * b + 2.0 * kk - 4.0 * R2 * dot(u.xy, u.xy),
                     4.0 * b * kk - 8.0 * R2 * dot(o.xy, u.xy),
                     kk * kk - 4.0 * R2 * dot(o.xy, o.xy));
    float tau = blr_quartic_first(coef);
    return tau < 0.0 ? -1.0 : (t0 + tau) / len;
}
// F = (|P|² + R² − r²)² − 4R²(x² + y²)
vec3 blr_geo_gradient(vec3 P) {
    float k = dot(P, P) + BLR_MAJOR * BLR_MAJOR - BLR_MINOR * BLR_MINOR;
    return 4.0 * k * P - 8.0 * BLR_MAJOR * BLR_MAJOR * vec3(P.xy, 0.0);
}
mat3 blr_geo_hessian(vec3 P) {
    float k = dot(P, P) + BLR_MAJOR * BLR_MAJOR - BLR_MINOR * BLR_MINOR;
    float R8 = 8.0 * BLR_MAJOR * BLR_MAJOR;
    return 8.0 * outerProduct(P, P) + mat3(4.0 * k - R8, 0.0, 0.0, 0.0, 4.0 * k - R8, 0.0,
                                           0.0, 0.0, 4.0 * k);
}
vec2 blr_geo_uv(vec3 P) {
    return vec2(24.0 / BLR_TAU * atan(P.y, P.x),
                8.0 / BLR_TAU * atan(P.z, length(P.xy) - BLR_MAJOR));
}
// ψ = atan(z, ρ − R): dψ = ((ρ − R) dz − z dρ) / ((ρ − R)² + z²), dρ = (x dx + y dy) / ρ
mat3x2 blr_geo_uv_jacobian(vec3 P) {
    float rho = max(length(P.xy), 1e-6), w = rho - BLR_MAJOR;
    vec3 dpsi = vec3(-P.z * P.xy / rho, w) / max(w * w + P.z * P.z, 1e-12);
    return transpose(mat2x3(24.0 / BLR_TAU * blr_longitude_gradient(P), 8.0 / BLR_TAU * dpsi));
}
"""

# An object's shared part: the hit point, p = uv (and its Jacobian), every attribute.
_OBJECT = """
vec3 blr_hit_point(vec3 d, out float t) {
    t = blr_geo_distance(blr_eye, d);
    blr_hit = t > 0.0;
    if (!blr_hit) t = max(-dot(blr_eye, d) / dot(d, d), 0.0);  // closest approach: finite
    return blr_eye + t * d;
}
vec2 blr_plane_ray(vec3 d) { float t; return blr_geo_uv(blr_hit_point(d, t)); }
vec2 blr_plane(vec2 s) { return blr_plane_ray(blr_ray(s)); }

// dP/ds_i = t (d_i - (g.d_i / g.d) d): P moves within the surface (g its gradient)
void blr_position_jacobian(vec3 d, out vec3 P, out vec3 dPdx, out vec3 dPdy) {
    float t;
    P = blr_hit_point(d, t);
    vec3 g = blr_geo_gradient(P);
    float gd = dot(g, d);
    gd = abs(gd) > 1e-20 ? gd : 1e-20;
    dPdx = t * (blr_dirdx - (dot(g, blr_dirdx) / gd) * d);
    dPdy = t * (blr_dirdy - (dot(g, blr_dirdy) / gd) * d);
}

void blr_plane_jacobian_ray(vec3 d, out vec2 p, out vec2 dpdx, out vec2 dpdy) {
    vec3 P, dPdx, dPdy;
    blr_position_jacobian(d, P, dPdx, dPdy);
    mat3x2 J = blr_geo_uv_jacobian(P);
    p = blr_geo_uv(P);
    dpdx = J * dPdx;
    dpdy = J * dPdy;
}

void blr_plane_jacobian(vec2 s, out vec2 p, out vec2 dpdx, out vec2 dpdy) {
    blr_plane_jacobian_ray(blr_ray(s), p, dpdx, dpdy);
}

// position and uv with their derivatives (every object's; the normal is each kind's own)
void blr_surface_uv(vec3 d, inout blr_Surface a) {
    blr_position_jacobian(d, a.position, a.dpositiondx, a.dpositiondy);
    mat3x2 J = blr_geo_uv_jacobian(a.position);
    a.uv = blr_geo_uv(a.position);
    a.duvdx = J * a.dpositiondx;
    a.duvdy = J * a.dpositiondy;
}
"""

# The attributes of an implicit surface: the normal is its gradient's direction.
_IMPLICIT_SURFACE = """
blr_Surface blr_surface(vec3 d) {
    blr_Surface a;
    blr_surface_uv(d, a);
    vec3 g = blr_geo_gradient(a.position);
    float len = max(length(g), 1e-20);
    float side = dot(g, d) > 0.0 ? -1.0 : 1.0;  // face the eye
    vec3 n = g / len;
    mat3 H = blr_geo_hessian(a.position);
    vec3 hx = H * a.dpositiondx, hy = H * a.dpositiondy;
    a.normal = side * n;
    a.dnormaldx = side * (hx - n * dot(n, hx)) / len;
    a.dnormaldy = side * (hy - n * dot(n, hy)) / len;
    return a;
}
"""

# A mesh's fragment: the triangle it belongs to (`render/mesh.py`'s flat attributes) is the
# surface. Its plane is F(P) = g·(P − a) with g = (b − a) × (c − a); the uv is affine in P on
# it, through the barycentric weights (β, γ) of b and c, which are linear in P − a (so their
# derivatives are the same function of dP). The shading normal interpolates the corners'
# normals by those weights and is normalised; it faces the eye as the face does. Every
# derivative is analytic at the sample's own ray (exact on the triangle's plane, as the
# analytic surfaces' are), not a 2×2-quad difference: a jittered sample's derivatives are its
# own, and a pixel at a triangle's edge gets no difference across two triangles.
MESH = """
flat in vec3 blr_va; flat in vec3 blr_vb; flat in vec3 blr_vc;
flat in vec2 blr_ta; flat in vec2 blr_tb; flat in vec2 blr_tc;
flat in vec3 blr_na; flat in vec3 blr_nb; flat in vec3 blr_nc;
vec2 blr_bary(vec3 v) {  // the weights of b and c for the displacement v from a
    vec3 e0 = blr_vb - blr_va, e1 = blr_vc - blr_va;
    float d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
    float v0 = dot(v, e0), v1 = dot(v, e1);
    return vec2(d11 * v0 - d01 * v1, d00 * v1 - d01 * v0) / (d00 * d11 - d01 * d01);
}
vec3 blr_geo_gradient(vec3 P) { return cross(blr_vb - blr_va, blr_vc - blr_va); }
float blr_geo_distance(vec3 e, vec3 d) {
    vec3 g = blr_geo_gradient(e);
    float gd = dot(g, d);
    return dot(g, blr_va - e) / (abs(gd) > 1e-30 ? gd : 1e-30);
}
vec2 blr_geo_uv(vec3 P) {
    return blr_ta + mat2(blr_tb - blr_ta, blr_tc - blr_ta) * blr_bary(P - blr_va);
}
mat3x2 blr_geo_uv_jacobian(vec3 P) {
    mat2 E = mat2(blr_tb - blr_ta, blr_tc - blr_ta);
    return mat3x2(E * blr_bary(vec3(1.0, 0.0, 0.0)), E * blr_bary(vec3(0.0, 1.0, 0.0)),
                  E * blr_bary(vec3(0.0, 0.0, 1.0)));
}
"""

_MESH_SURFACE = """
blr_Surface blr_surface(vec3 d) {
    blr_Surface a;
    blr_surface_uv(d, a);
    mat2x3 E = mat2x3(blr_nb - blr_na, blr_nc - blr_na);
    vec3 m = blr_na + E * blr_bary(a.position - blr_va);
    float len = max(length(m), 1e-20);
    vec3 n = m / len;
    vec3 g = blr_geo_gradient(a.position);
    vec3 face = dot(g, d) > 0.0 ? -g : g;  // the face's normal towards the eye
    float side = dot(m, face) < 0.0 ? -1.0 : 1.0;
    vec3 mx = E * blr_bary(a.dpositiondx), my = E * blr_bary(a.dpositiondy);
    a.normal = side * n;
    a.dnormaldx = side * (mx - n * dot(n, mx)) / len;
    a.dnormaldy = side * (my - n * dot(n, my)) / len;
    return a;
}
"""

_OBJECTS: dict[GeometryName, str] = {"sphere": _SPHERE, "hyperboloid": _HYPERBOLOID,
                                     "torus": _TORUS}
assert set(_OBJECTS) | {"plane"} == set(GEOMETRIES)  # one GLSL definition per scene geometry


def surface_glsl(geometry: GeometryName = "plane") -> str:
    """The wrapper's surface functions for `geometry`: `blr_plane_ray(d)` (p, the uv),
    `blr_plane_jacobian_ray(d, p, dpdx, dpdy)`, `blr_surface(d)` (every attribute with its
    derivatives) and the flag `blr_hit`. Needs `blr_eye`, `blr_dirdx/y` and `blr_ray`."""
    if geometry == "plane":
        return PLANE + SURFACE_STRUCT + PLANE_SURFACE
    if is_mesh(geometry):
        return SURFACE_STRUCT + MESH + _OBJECT + _MESH_SURFACE
    if geometry not in _OBJECTS:
        raise ValueError(f"unknown geometry {geometry!r} ({', '.join(GEOMETRIES)})")
    return SURFACE_STRUCT + _LONGITUDE + _OBJECTS[geometry] + _OBJECT + _IMPLICIT_SURFACE


# A sample's contribution where misses count: (colour, 1) on the surface, nothing off it, so
# the accumulated alpha is the covered weight (`sampling`).
COVERED_SAMPLE = """
vec4 blr_sample(vec3 d) {
    vec3 c = blr_eval_ray(d);
    return blr_hit ? vec4(c, 1.0) : vec4(0.0);
}
"""

# A mesh's sample (`render/mesh.py`): the fragment at pixel centre c of a draw jittered by
# `blr_jitter` sees the ray through c - blr_jitter; `blr_weight` is the sample's weight.
MESH_MAIN = COVERED_SAMPLE + """
uniform vec2 blr_jitter;
uniform float blr_weight;
void main() { blr_color = blr_weight * blr_sample(blr_ray(gl_FragCoord.xy - blr_jitter)); }
"""
