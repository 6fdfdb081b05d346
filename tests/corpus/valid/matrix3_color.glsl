// matrix3_color: a mat3 colour-space transform, its transpose, mat3 * vec3 and matrix
// column access m[1], with a non-square mat2x3 product.
const mat3 YUV = mat3(0.299, -0.14713, 0.615,
                      0.587, -0.28886, -0.51499,
                      0.114, 0.436, -0.10001);

vec3 shade(vec2 p) {
    vec3 rgb = vec3(fract(p.x * 0.5), fract(p.y * 0.5), fract((p.x + p.y) * 0.25));
    vec3 yuv = YUV * rgb;
    yuv.yz *= 1.0 + 0.5 * sin(p.x);
    mat3 back = transpose(YUV);
    vec3 col = back * yuv * 0.5 + YUV[1] * 0.1;
    mat2x3 proj = mat2x3(rgb, yuv);
    col += proj * vec2(0.05, 0.02);
    return clamp(col, 0.0, 1.0);
}
