// Oren-Nayar diffuse as the course writes it: acos, a TBN projection, sin and tan.

// What does not depend on the light: main() computes it once before a light loop
struct OrenNayarView
{
    float a; // 1 - 0.5 sigma2 / (sigma2 + 0.57)
    float b; // 0.45 sigma2 / (sigma2 + 0.09)
    float angleNV; // acos(N.V)
    vec3 Vtb; // V projected on the tangent plane, unit length (0 along N)
};

OrenNayarView orenNayarView(vec3 N, vec3 V, float sigma2)
{
    // clamp: acos of a dot product rounded past +-1 is NaN
    float dotNV = clamp(dot(N, V), -1.0, 1.0);
    float a = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    float b = 0.45 * sigma2 / (sigma2 + 0.09);
    // safeNormalize: the projection vanishes when V is along N
    return OrenNayarView(a, b, acos(dotNV), safeNormalize(V - N * dotNV));
}

float orenNayar(vec3 N, vec3 L, vec3 V, OrenNayarView view)
{
    // clamp: acos of a dot product rounded past +-1 is NaN
    float dotNL = clamp(dot(N, L), -1.0, 1.0);
    float angleNL = acos(dotNL);
    // safeNormalize: the projection vanishes when L is along N
    vec3 Ltb = safeNormalize(L - N * dotNL);
    float alpha = max(view.angleNV, angleNL);
    // min: tan(acos(0)) is -2.29e7 in fp32 (a sign flip); stop just short of pi/2
    float beta = min(min(view.angleNV, angleNL), 1.5703);
    float c = sin(alpha) * tan(beta);
    float gamma = max(0.0, dot(view.Vtb, Ltb));
    return clamp(dotNL, 0.0, 1.0) * (view.a + view.b * gamma * c);
}
