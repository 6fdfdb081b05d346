// bl_mod(x, c, w): mod(x, c) band-limited for uniform c != 0: c fract^(x / c, w / |c|), on the
// exactly reduced remainder. c = 0 (undefined in GLSL) gives ~0, not NaN.
// requires: bl_fract bl_modreduce
T bl_mod(T x, P c, T w) {
    T cc = T(c);
    T cs = mix(cc, T(1e-30), BT(step(abs(cc), T(1e-30))));
    return cs * bl_fract(bl_modreduce(x, cs) / cs, w / abs(cs));
}
