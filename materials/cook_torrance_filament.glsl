// GGX distribution, Filament's form: 1 - NoH^2 as |N x H|^2, exact where NoH ~ 1.
float ggxDistribution(vec3 N, vec3 H, float NoH, float alpha)
{
    vec3 NxH = cross(N, H);
    float a = NoH * alpha;
    float k = alpha / (dot(NxH, NxH) + a * a);
    return k * k * 0.31830989; // 1 / pi
}
