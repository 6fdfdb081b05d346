// compound_ops: +=, -=, *=, /=, pre/post ++ and --, integer % and /, int-to-float conversions.
vec3 shade(vec2 p) {
    int n = int(floor(p.x)) * 7 + int(floor(p.y)) * 3;
    n = n % 11;
    if (n < 0) n += 11;
    int m = n;
    m++;
    --m;
    ++m;
    m /= 2;
    float v = float(n);
    v -= 1.5;
    v *= 0.2;
    v /= 1.1;
    v += fract(p.x);
    float w = float(m--) / 6.0;
    return vec3(fract(v), w, float(m) / 6.0);
}
