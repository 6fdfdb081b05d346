// simplex_noise_2d: 2D simplex noise, webgl-noise style: skew to the simplex lattice, three
// corners, mod289/permute hash, gradient direction from the hash, (0.5 - r^2)^4 falloff.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

vec3 mod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 mod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 permute(vec3 x) { return mod289(((x * 34.0) + 1.0) * x); }

float snoise(vec2 v) {
    float F2 = 0.36602540378;  // (sqrt(3) - 1) / 2
    float G2 = 0.21132486540;  // (3 - sqrt(3)) / 6
    vec2 i = floor(v + (v.x + v.y) * F2);
    vec2 x0 = v - i + (i.x + i.y) * G2;
    vec2 o = x0.x > x0.y ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
    vec2 x1 = x0 - o + G2;
    vec2 x2 = x0 - 1.0 + 2.0 * G2;
    i = mod289(i);
    vec3 h = permute(permute(i.y + vec3(0.0, o.y, 1.0)) + i.x + vec3(0.0, o.x, 1.0));
    vec3 ang = h * (6.2831853 / 289.0);
    vec3 g = vec3(dot(vec2(cos(ang.x), sin(ang.x)), x0),
                  dot(vec2(cos(ang.y), sin(ang.y)), x1),
                  dot(vec2(cos(ang.z), sin(ang.z)), x2));
    vec3 m = max(0.5 - vec3(dot(x0, x0), dot(x1, x1), dot(x2, x2)), 0.0);
    m = m * m;
    m = m * m;
    return 70.0 * dot(m, g);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 6.0;
    float n = snoise(st) * 0.5 + 0.5;
    gl_FragColor = vec4(vec3(n), 1.0);
}
