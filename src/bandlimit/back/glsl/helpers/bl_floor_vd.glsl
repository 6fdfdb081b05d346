// bl_floor_vd(x, w): (bl_floor(x, w), bl_floor_dx(x, w)) from one bl_fract_vd.
// requires: bl_fract_vd
// generic: no
vec2 bl_floor_vd(float x, float w) {
    vec2 f = bl_fract_vd(x, w);
    return vec2(x - f.x, 1.0 - f.y);
}
