// GGX distribution, the textbook form alpha^2 / (pi (NoH^2(alpha^2 - 1) + 1)^2).
float ggxDistribution(vec3 N, vec3 H, float NoH, float alpha)
{
    float a2 = alpha * alpha;
    float d = NoH * NoH * (a2 - 1.0) + 1.0;
    return a2 / (3.14159265 * d * d);
}
