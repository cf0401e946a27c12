// Oren-Nayar diffuse, trig-free: with alpha = max and beta = min of the angles
// (N, L), (N, V), the course's gamma*sin(alpha)*tan(beta) is exactly
// max(0, L*V - NL*NV) / max(NL, NV) (pbrt, Cycles). D = NL*(a + b*gamma*c) is
// then written a*NL + b*s*NL/max(NL, NV), whose ratio stays in [0, 1].

// What does not depend on the light: main() computes it once before a light loop
struct OrenNayarView
{
    float a; // 1 - 0.5 sigma2 / (sigma2 + 0.57)
    float b; // 0.45 sigma2 / (sigma2 + 0.09)
    float NV; // N.V clamped to [0, 1]
};

OrenNayarView orenNayarView(vec3 N, vec3 V, float sigma2)
{
    float a = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    float b = 0.45 * sigma2 / (sigma2 + 0.09);
    // clamp: a dot product rounded past 1 must not make 1 - NV^2 negative
    return OrenNayarView(a, b, clamp(dot(N, V), 0.0, 1.0));
}

float orenNayar(vec3 N, vec3 L, vec3 V, OrenNayarView view)
{
    // clamp: a dot product rounded past 1 must not make 1 - NL^2 negative
    float NL = clamp(dot(N, L), 0.0, 1.0);
    float s = max(0.0, dot(L, V) - NL * view.NV);
    // max: at N*L = N*V = 0 the ratio is 0/0; the floor makes it 0
    float ratio = NL / max(max(NL, view.NV), MIN_DIVISOR);
    return view.a * NL + view.b * s * ratio;
}
