// Phong specular: S = (Rv*L)^ns, Rv the view vector mirrored about N (course 4.3).
// Rv rather than Rl: it does not depend on the light. mediump form: fp16 holds no
// exponent past 2^14 (phong.glsl is the highp form).
float phong(vec3 N, vec3 L, vec3 V, float ns)
{
    vec3 Rv = reflect(-V, N);
    float dotRvL = clamp(dot(Rv, L), 0.0, 1.0);
    // N.L > 0: no highlight from a light behind or at the horizon, nor for a zero normal;
    // float(b) is b ? 1.0 : 0.0, and 4 % faster on Mesa llvmpipe (BENCHMARKS.md)
    float lit = float(dot(N, L) > 0.0);
    // clamp: pow(0, 0) is undefined (GLSL spec), ns -> 0 tends to S = 1; and past
    // MAX_EXPONENT fp16 holds no ns (pow(1, inf) is NaN)
    return lit * pow(dotRvL, clamp(ns, MIN_EXPONENT, MAX_EXPONENT));
}
