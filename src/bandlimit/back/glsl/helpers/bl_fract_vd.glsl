// bl_fract_vd(x, w): (bl_fract(x, w), bl_fract_dx(x, w)) from one call: one branch, and the
// regime's shared work (the z's and exps of the near form, the sin, cos and exp of the far
// one) computed once, so a covariance term's slope costs no second evaluation.
// requires: bl_comb_far bl_comb_near bl_fract_far bl_fract_near
// generic: no
vec2 bl_fract_vd(float x, float w) {
    float u = fract(x);
    if (w <= 0.18) {
        return vec2(bl_fract_near(u, w), 1.0 - bl_comb_near(u, w));
    }
    return vec2(bl_fract_far(u, w), 1.0 - bl_comb_far(u, w));
}
