// Oren-Nayar diffuse as the course writes it: acos, a TBN projection, sin and tan.
float orenNayar(vec3 N, vec3 L, vec3 V, float sigma2)
{
    float a = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    float b = 0.45 * sigma2 / (sigma2 + 0.09);
    // clamp: acos of a dot product rounded past +-1 is NaN
    float dotNL = clamp(dot(N, L), -1.0, 1.0);
    float dotNV = clamp(dot(N, V), -1.0, 1.0);
    float angleNL = acos(dotNL);
    float angleNV = acos(dotNV);
    // safeNormalize: the projections vanish when L or V is along N
    vec3 Ltb = safeNormalize(L - N * dotNL);
    vec3 Vtb = safeNormalize(V - N * dotNV);
    float alpha = max(angleNV, angleNL);
    // min: tan(acos(0)) is -2.29e7 in fp32 (a sign flip); stop just short of pi/2
    float beta = min(min(angleNV, angleNL), 1.5703);
    float c = sin(alpha) * tan(beta);
    float gamma = max(0.0, dot(Vtb, Ltb));
    return clamp(dotNL, 0.0, 1.0) * (a + b * gamma * c);
}
