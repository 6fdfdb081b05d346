// uniforms_time: animated ripples; Shadertoy's implicit iTime next to declared user uniforms
// (float and vec3).
uniform float u_scale;
uniform vec3 u_tint;

vec3 shade(vec2 p) {
    vec2 c = p - vec2(4.0, 4.0);
    float d = length(c) * u_scale;
    float wave = 0.5 + 0.5 * sin(d * 2.0 - iTime * 3.0);
    return u_tint * wave + vec3(0.05);
}
