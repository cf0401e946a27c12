// Oren-Nayar diffuse, trig-free (pbrt, Cycles): D = N.L (A + B max(0, cos phi) sin(alpha) tan(beta)),
// alpha and beta the larger and smaller of the angles (N, L) and (N, V), phi the angle between
// L and V about N; max(0, cos phi) sin(alpha) tan(beta) is exactly s / max(N.L, N.V) with
// s = max(0, L.V - N.L N.V), so D = A N.L + B s N.L / max(N.L, N.V), a ratio in [0, 1].
// A view below the horizon (N.V < 0, an interpolated normal at a silhouette) is the grazing
// view in its azimuth, V' = unit(V - N (N.V)), N.V' = 0.

struct OrenNayarView { float a; float b; float NoV; vec3 V; }; // A, B, N.V in [0, 1], the view the lobe sees

OrenNayarView orenNayarView(vec3 N, vec3 V, float sigma2)
{
    float VoN = dot(N, V);
    // V' for every view, with no select: V - N min(N.V, 0) is V itself above the horizon
    // (normalised again: a rounding), V's projection on the tangent plane below it (a
    // select costs both sides on a SIMD rasteriser); safeNormalize: V along -N has no
    // azimuth (no V': s = 0)
    vec3 seen = safeNormalize(V - N * min(VoN, 0.0));
    float a = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    return OrenNayarView(a, 0.45 * sigma2 / (sigma2 + 0.09), saturate(VoN), seen);
}

// V reaches the lobe through the view alone (view.V: the view it sees)
float orenNayar(vec3 N, vec3 L, OrenNayarView view)
{
    float NoL = saturate(dot(N, L));
    float s = max(0.0, dot(L, view.V) - NoL * view.NoV);
    // max: at N.L = N.V = 0 the ratio is 0/0; the floor makes it 0
    return view.a * NoL + view.b * s * (NoL / max(max(NoL, view.NoV), MIN_DIVISOR));
}
