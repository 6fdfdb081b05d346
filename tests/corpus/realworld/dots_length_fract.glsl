// dots_length_fract: polka dots, length(fract(p) - 0.5) < r via smoothstep.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float d = length(fract(p * 1.5) - 0.5);
    float dot_ = smoothstep(0.3, 0.29, d);
    return mix(vec3(0.9, 0.2, 0.3), vec3(1.0), dot_);
}
