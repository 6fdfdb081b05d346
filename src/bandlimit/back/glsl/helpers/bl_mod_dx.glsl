// bl_mod_dx(x, c, w): d/dx of bl_mod: fract^'(x / c, w / |c|) (the chain rule's 1/c cancels
// the factor c).
// requires: bl_fract_dx bl_modreduce
T bl_mod_dx(T x, P c, T w) {
    T cc = T(c);
    T cs = mix(cc, T(1e-30), BT(step(abs(cc), T(1e-30))));
    return bl_fract_dx(bl_modreduce(x, cs) / cs, w / abs(cs));
}
