// Minnaert diffuse: D = (N*L * N*V)^m, darker towards the limb (course 4.3).
float minnaert(vec3 N, vec3 L, vec3 V, float m)
{
    float x = clamp(dot(N, L), 0.0, 1.0) * clamp(dot(N, V), 0.0, 1.0);
    // x > 0: grazing or back-lit gets no light, m = 0 included (pow(0, 0) is undefined)
    // max: at m = 0, pow(x, 0) = exp2(0 * log2(x)) is NaN where a tiny x flushes to 0
    return x > 0.0 ? pow(x, max(m, MIN_EXPONENT)) : 0.0;
}
