// bl_pulsetrain_upper_dx(x, c, w): d/dx of bl_pulsetrain_upper.
// requires: bl_pulsetrain_dx
T bl_pulsetrain_upper_dx(T x, P c, T w) {
    return -bl_pulsetrain_dx(x, c, w);
}
