// bl_pulsetrain_vd(x, c, w): (bl_pulsetrain(x, c, w), bl_pulsetrain_dx(x, c, w)) from one
// call: one branch, each fract's regime work shared by the value and the slope.
// requires: bl_comb_far bl_comb_near bl_fract_far bl_fract_near
// generic: no
vec2 bl_pulsetrain_vd(float x, float c, float w) {
    float cc = clamp(c, 0.0, 1.0);
    float u = fract(x);
    float v = fract(u - cc);
    if (w <= 0.18) {
        return vec2(cc - bl_fract_near(u, w) + bl_fract_near(v, w),
                    bl_comb_near(u, w) - bl_comb_near(v, w));
    }
    return vec2(cc - bl_fract_far(u, w) + bl_fract_far(v, w), bl_comb_far(u, w) - bl_comb_far(v, w));
}
