// GGX distribution, Filament's form: 1 - NoH^2 as |N x H|^2, exact where NoH ~ 1.
float ggxDistribution(vec3 N, vec3 H, float NoH, float alpha)
{
    vec3 NxH = cross(N, H);
    float a = NoH * alpha;
    // max: for a unit H the sum is never below alpha^2; H = 0 (V = -L) would make it 0/0
    float k = alpha / max(dot(NxH, NxH) + a * a, alpha * alpha);
    return k * k * 0.31830989; // 1 / pi
}
