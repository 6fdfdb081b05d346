vec3 shade(vec2 p) {
    /* the comment never ends
    return vec3(p.x);
}
