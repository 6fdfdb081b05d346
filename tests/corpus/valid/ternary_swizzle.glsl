// ternary_swizzle: nested ternaries, swizzle reads (.yx, .rgb, .bgr) and swizzle
// assignments (col.rg = ..., col.b *= ...).
vec4 shade(vec2 p) {
    vec2 f = fract(p.yx * vec2(0.5, 1.0));
    vec4 col = vec4(0.0, 0.0, 0.5, 1.0);
    col.rg = f;
    col.b *= f.x > 0.5 ? (f.y > 0.5 ? 2.0 : 1.5) : 0.5;
    col.rgb = col.x + col.y > 1.0 ? col.bgr : col.rgb;
    col.a = 1.0;
    return col;
}
