// bl_round(x, w): round(x) band-limited: floor^(x + 0.5, w) (the halfway rule is a null set),
// as (x + 0.5) - fract^(fract(x) + 0.5, w): the smoothed part never sees the rounding of x + 0.5.
// requires: bl_fract
T bl_round(T x, T w) {
    return (x + 0.5) - bl_fract(fract(x) + 0.5, w);
}
