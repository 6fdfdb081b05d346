// wood — wood grain (the paper's Table 2, 51 lines, 18 exprs): growth rings around an axis,
// perturbed by two octaves of value noise, with a sharp late-wood edge in each ring and a fine
// stretched grain. The rings are `fract` of the perturbed distance, profiled by two
// smoothsteps; each value-noise call (a hash of the lattice cell, smoothly interpolated) is one
// `noise` site, band-limited by its Gaussian attenuation.
float hash(vec2 c) {
    return fract(sin(dot(c, vec2(127.1, 311.7))) * 43758.5453);
}

float vnoise(vec2 q) {
    vec2 i = floor(q);
    vec2 f = q - i;
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = hash(i);
    float b = hash(i + vec2(1.0, 0.0));
    float c = hash(i + vec2(0.0, 1.0));
    float d = hash(i + vec2(1.0, 1.0));
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

float turbulence(vec2 q) {
    float sum = 0.0;
    float amp = 0.5;
    for (int octave = 0; octave < 2; octave++) {
        sum += amp * vnoise(q);
        q = q * 2.03 + vec2(5.2, 1.3);
        amp *= 0.5;
    }
    return sum;
}

vec3 shade(vec2 p) {
    vec3 early = vec3(0.78, 0.56, 0.33);
    vec3 late = vec3(0.45, 0.26, 0.12);
    // rings around an axis parallel to the grain, off the view's centre
    vec2 axis = p - vec2(-2.5, 0.0);
    float r = length(axis * vec2(1.0, 0.35)) * 1.6;
    r += 0.9 * turbulence(p * vec2(1.2, 0.4));
    float ring = fract(r);
    float edge = smoothstep(0.55, 0.75, ring) * (1.0 - smoothstep(0.85, 1.0, ring));
    vec3 wood = mix(early, late, edge);
    // fine grain along the fibres
    float grain = vnoise(p * vec2(3.0, 28.0));
    wood *= 0.85 + 0.3 * grain;
    return wood;
}
