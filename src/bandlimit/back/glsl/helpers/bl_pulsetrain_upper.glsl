// bl_pulsetrain_upper(x, c, w): the composite step(c, fract(x)) band-limited: 1 on [k + c, k + 1),
// the complement of bl_pulsetrain (they differ on a null set only).
// requires: bl_pulsetrain
T bl_pulsetrain_upper(T x, P c, T w) {
    return 1.0 - bl_pulsetrain(x, c, w);
}
