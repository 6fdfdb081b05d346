// control_const_array_lookup: a const float array of band edges walked by a constant loop,
// counting how many edges lie below the value (a staircase).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
const float EDGES[5] = float[5](0.1, 0.25, 0.45, 0.7, 0.85);

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y;
    float t = fract(uv.x * 1.5 + uv.y * 0.5);
    float level = 0.0;
    for (int i = 0; i < 5; i++) {
        level += step(EDGES[i], t);
    }
    fragColor = vec4(vec3(level / 5.0), 1.0);
}
