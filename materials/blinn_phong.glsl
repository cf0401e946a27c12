// Blinn-Phong specular: S = norm(ns)*(N*H)^ns with H halfway between L and V (course 4.3).
// highp form (blinn_phong_mediump.glsl is the fp16 form).
float blinnPhong(vec3 N, vec3 L, vec3 H, float ns)
{
    float dotNH = clamp(dot(N, H), 0.0, 1.0);
    // N.L > 0: no highlight from a light behind or at the horizon, nor for a zero normal;
    // float(b) is b ? 1.0 : 0.0, and 4 % faster on Mesa llvmpipe (BENCHMARKS.md)
    float lit = float(dot(N, L) > 0.0);
    // max: pow(0, 0) is undefined (GLSL spec), ns -> 0 tends to S = 1
    float n = max(ns, MIN_EXPONENT);
    return lit * blinnPhongNormalization(n) * pow(dotNH, n);
}
