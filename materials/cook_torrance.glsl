// Cook-Torrance specular (Walter et al. 2007; Filament's brdf.fs): S = pi D Vis F N.L with GGX's
// D (ggxPiD is pi D), the height-correlated Smith visibility Vis and Fresnel's F; the pi because
// the course's Lambert carries no 1/pi either.

float cookTorrance(vec3 N, vec3 L, vec3 V, vec3 H, CookTorranceView view, float f0)
{
    float NoH = dot(N, H);
    float VoH = dot(V, H);
    float visNoL = smithVisNoL(saturate(dot(N, L)), view);
    // F Vis N.L first, both bounded: pi D times them may overflow fp16, but then no factor is
    // 0; min: the overflow stops at MAX_VALUE (inf * 0 would be NaN)
    float S = min(fresnel(saturate(VoH), f0) * visNoL * ggxPiD(N, H, view.alpha), MAX_VALUE);
    // N.H > 0 and V.H > 0 (Walter et al.'s characteristic functions): H = 0 at V = -L reflects nothing
    return min(NoH, VoH) > 0.0 ? S : 0.0;
}
