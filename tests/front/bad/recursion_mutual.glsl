float odd(int n);

float even(int n) { return n == 0 ? 1.0 : odd(n - 1); }
float odd(int n) { return n == 0 ? 0.0 : even(n - 1); }

vec3 shade(vec2 p) {
    return vec3(even(int(p.x)));
}
