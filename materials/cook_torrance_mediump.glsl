// Cook-Torrance specular: GGX distribution x height-correlated Smith visibility
// x Fresnel (Walter et al. 2007; Filament's brdf.fs). S = pi*D*Vis*F*NoL: the
// course's Lambert carries no 1/pi, so this term is scaled to match it.
// mediump form: S and its factors can overflow fp16 (cook_torrance.glsl is the highp form).

// What does not depend on the light: main() computes it once before a light loop
struct CookTorranceView
{
    float alpha; // GGX alpha = roughness^2, floored
    float NoV; // N.V clamped to [0, 1]
    float smithV; // the view's square root in Smith's lambdaV: sqrt(NoV^2 (1 - a^2) + a^2)
};

CookTorranceView cookTorranceView(vec3 N, vec3 V, float roughness)
{
    // max: alpha = 0 makes GGX 0/0; 0.045^2 is Filament's floor (0.089^2 for fp16)
    float alpha = max(roughness * roughness, MIN_GGX_ALPHA);
    // clamp: a view below the horizon (an interpolated normal) counts as grazing
    float NoV = clamp(dot(N, V), 0.0, 1.0);
    float a2 = alpha * alpha;
    return CookTorranceView(alpha, NoV, sqrt((NoV - a2 * NoV) * NoV + a2));
}

// Smith's height-correlated visibility times N.L: 0.5 NoL / (lambdaV + lambdaL),
// at most 0.5 / alpha (Vis alone grows without bound at a grazing view)
float smithGGXCorrelatedNoL(CookTorranceView view, float NoL)
{
    float a2 = view.alpha * view.alpha;
    float lambdaV = NoL * view.smithV;
    float lambdaL = view.NoV * sqrt((NoL - a2 * NoL) * NoL + a2);
    // max: at N.L = N.V = 0 the sum is 0 (0/0); NoL = 0 on top makes the result 0
    return 0.5 * NoL / max(lambdaV + lambdaL, MIN_DIVISOR);
}

float cookTorrance(vec3 N, vec3 L, vec3 V, vec3 H, CookTorranceView view, float f0)
{
    float NoL = clamp(dot(N, L), 0.0, 1.0);
    float NoH = dot(N, H);
    float VoH = dot(V, H);
    float D = ggxDistribution(N, H, clamp(NoH, 0.0, 1.0), view.alpha);
    // F * Vis first: both are bounded, so when pi*D times it overflows fp16 no factor
    // is 0 (inf * 0 is NaN)
    float FVis = fresnel(min(VoH, 1.0), f0) * smithGGXCorrelatedNoL(view, NoL);
    float S = FVis * (3.14159265 * D);
    // N.H > 0 and V.H > 0 (Walter et al.'s characteristic functions): H = 0 at V = -L
    // reflects nothing; min: a grazing view of a smooth mirror overflows fp16
    return NoH > 0.0 && VoH > 0.0 ? min(S, MAX_VALUE) : 0.0;
}
