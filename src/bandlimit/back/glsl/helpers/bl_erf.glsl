// bl_erf(x): the error function (not a GLSL built-in): |error| < 4e-7 on all reals in
// float32 (the formula itself: 8e-8).
// requires: bl_erfc
T bl_erf(T x) {
    return sign(x) * (1.0 - bl_erfc(abs(x)));
}
