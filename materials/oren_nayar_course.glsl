// Oren-Nayar diffuse as the course writes it: D = N.L (A + B max(0, cos phi) sin(alpha) tan(beta)),
// alpha and beta the larger and smaller of the angles (N, L) and (N, V) from acos, cos phi from
// L and V projected on the tangent plane (V's projection is in the view terms).

struct OrenNayarView { float a; float b; float angleV; vec3 Vt; }; // A, B, angle (N, V), V projected

OrenNayarView orenNayarView(vec3 N, vec3 V, float sigma2)
{
    float a = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    float b = 0.45 * sigma2 / (sigma2 + 0.09);
    float VoN = dot(N, V);
    // saturate: acos of a dot product rounded past 1 is NaN; a view below the horizon (an
    // interpolated normal at a silhouette) is the grazing view in its azimuth, angle pi/2
    // safeNormalize: the projection vanishes when V is along N
    return OrenNayarView(a, b, acos(saturate(VoN)), safeNormalize(V - N * VoN));
}

// V reaches the lobe through the view alone (view.angleV, view.Vt)
float orenNayar(vec3 N, vec3 L, OrenNayarView view)
{
    float NoL = clamp(dot(N, L), -1.0, 1.0); // clamp: acos of a dot product rounded past +-1 is NaN
    float angleL = acos(NoL);
    // min: tan(acos(0)) is -2.29e7 in fp32 (a sign flip); beta stops just short of pi/2
    float c = sin(max(view.angleV, angleL)) * tan(min(min(view.angleV, angleL), 1.5703));
    // safeNormalize: the projection vanishes when L is along N
    float cosPhi = dot(view.Vt, safeNormalize(L - N * NoL));
    return saturate(NoL) * (view.a + view.b * max(0.0, cosPhi) * c);
}
