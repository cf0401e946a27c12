// Phong specular: S = (Rv*L)^ns, Rv the view vector mirrored about N (course 4.3).
// Rv rather than Rl: it does not depend on the light. highp form (phong_mediump.glsl
// is the fp16 form).
float phong(vec3 N, vec3 L, vec3 V, float ns)
{
    vec3 Rv = reflect(-V, N);
    float dotRvL = clamp(dot(Rv, L), 0.0, 1.0);
    // N.L > 0: no highlight from a light behind or at the horizon, nor for a zero normal;
    // float(b) is b ? 1.0 : 0.0, and 4 % faster on Mesa llvmpipe (BENCHMARKS.md)
    float lit = float(dot(N, L) > 0.0);
    // max: pow(0, 0) is undefined (GLSL spec), ns -> 0 tends to S = 1
    return lit * pow(dotRvL, max(ns, MIN_EXPONENT));
}
