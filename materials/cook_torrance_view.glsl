// GGX's terms that depend on the view but not on the light (Cook-Torrance's and glTF's
// metallic-roughness BRDF share them): alpha, alpha^2, N.V and the Smith visibility's lambdaV / N.L
struct CookTorranceView { float alpha; float a2; float NoV; float smithV; }; // smithV: lambdaV / N.L

CookTorranceView cookTorranceView(vec3 N, vec3 V, float roughness)
{
    float alpha = max(roughness * roughness, MIN_GGX_ALPHA); // max: alpha = 0 makes GGX 0/0
    float a2 = alpha * alpha;
    float NoV = saturate(dot(N, V)); // saturate: a view below the horizon counts as grazing
    return CookTorranceView(alpha, a2, NoV, sqrt((NoV - a2 * NoV) * NoV + a2));
}

// The height-correlated Smith visibility times N.L: Vis N.L = 0.5 N.L / (lambdaV + lambdaL),
// at most 0.5 / alpha
float smithVisNoL(float NoL, CookTorranceView view)
{
    float lambdaL = view.NoV * sqrt((NoL - view.a2 * NoL) * NoL + view.a2);
    // max: the sum is 0 at N.L = N.V = 0
    return 0.5 * NoL / max(NoL * view.smithV + lambdaL, MIN_DIVISOR);
}
