// bl_normtail(z): the upper tail 1 - Phi(z) of the standard normal for z >= 0, |error| < 3e-7
// in float32 (the formula: 7.5e-8; Abramowitz & Stegun 26.2.17): the density times a quintic
// in t = 1 / (1 + 0.2316419 z) (bl_tailratio), so a tail and bl_normpdf(z) beside it share one
// exp. Absolute accuracy only: a tail multiplied by a large number (bl_kink's |y| Phi(-|z|))
// needs bl_normcdf's relative accuracy.
// requires: bl_normpdf bl_tailratio
T bl_normtail(T z) {
    return bl_normpdf(z) * bl_tailratio(z);
}
