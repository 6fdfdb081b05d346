// texture_shade: shade entry with a declared sampler2D user uniform, texture() at a
// tiled coordinate and textureGrad() with explicit gradients.
uniform sampler2D u_tex;

vec3 shade(vec2 p) {
    vec3 base = texture(u_tex, p * 0.25).rgb;
    vec3 detail = textureGrad(u_tex, p * 1.5, vec2(0.01, 0.0), vec2(0.0, 0.01)).rgb;
    return base * 0.7 + detail * 0.3;
}
