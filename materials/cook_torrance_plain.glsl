// GGX distribution, the textbook form alpha^2 / (pi (NoH^2(alpha^2 - 1) + 1)^2).
float ggxDistribution(vec3 N, vec3 H, float NoH, float alpha)
{
    float a2 = alpha * alpha;
    // max: d >= alpha^2 exactly, but NoH^2(alpha^2 - 1) + 1 cancels near the peak and
    // its rounding (fp16 above all) can reach 0
    float d = max(NoH * NoH * (a2 - 1.0) + 1.0, a2);
    return a2 / (3.14159265 * d * d);
}
