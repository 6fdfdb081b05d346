float fib(float n) {
    if (n < 2.0) return n;
    return fib(n - 1.0) + fib(n - 2.0);
}

vec3 shade(vec2 p) {
    return vec3(fib(floor(p.x)));
}
