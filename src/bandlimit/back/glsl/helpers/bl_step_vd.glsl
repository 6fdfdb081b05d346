// bl_step_vd(edge, x, w): (bl_step(edge, x, w), bl_step_dx(edge, x, w)) on one z-score, one
// 1/w and one exp: Phi(z) from the tail of |z| and the density phi(|z|) / w beside it.
// requires: bl_normpdf bl_tailratio
// generic: no
vec2 bl_step_vd(float edge, float x, float w) {
    float iw = 1.0 / max(w, 1e-30);
    float z = clamp((x - edge) * iw, -30.0, 30.0);
    float za = abs(z);
    float phi = bl_normpdf(za);
    float q = phi * bl_tailratio(za);
    return vec2(z >= 0.0 ? 1.0 - q : q, phi * iw);
}
