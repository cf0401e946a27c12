// Cook-Torrance specular: GGX distribution x height-correlated Smith visibility
// x Fresnel (Walter et al. 2007; Filament's brdf.fs). S = pi*D*Vis*F*NoL: the
// course's Lambert carries no 1/pi, so this term is scaled to match it.
float smithGGXCorrelated(float NoV, float NoL, float alpha)
{
    float a2 = alpha * alpha;
    float lambdaV = NoL * sqrt((NoV - a2 * NoV) * NoV + a2);
    float lambdaL = NoV * sqrt((NoL - a2 * NoL) * NoL + a2);
    // the sum is >= NoV * alpha > 0 thanks to the floors below
    return 0.5 / (lambdaV + lambdaL);
}

float cookTorrance(vec3 N, vec3 L, vec3 V, vec3 H, float roughness, float f0)
{
    // max: alpha = 0 makes GGX 0/0; 0.045^2 is Filament's floor
    float alpha = max(roughness * roughness, MIN_GGX_ALPHA);
    float NoL = clamp(dot(N, L), 0.0, 1.0);
    // max: Smith's visibility divides by NoV at a grazing view (Filament, Godot)
    float NoV = max(dot(N, V), 1e-4);
    float NoH = clamp(dot(N, H), 0.0, 1.0);
    float VoH = clamp(dot(V, H), 0.0, 1.0);
    float D = ggxDistribution(N, H, NoH, alpha);
    float Vis = smithGGXCorrelated(NoV, NoL, alpha);
    return 3.14159265 * D * Vis * fresnel(VoH, f0) * NoL;
}
