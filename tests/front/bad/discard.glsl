void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    if (fragCoord.x < 10.0) discard;
    fragColor = vec4(1.0);
}
