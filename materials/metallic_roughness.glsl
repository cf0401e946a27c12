// glTF 2.0's metallic-roughness BRDF (the specification's Appendix B) times N.L: a Lambert
// diffuse carrying its 1/pi and the GGX specular D Vis of Cook-Torrance (ggxPiD, smithVisNoL),
// put together with Schlick's Fresnel by metallicRoughnessCombine (the option's file).
vec3 metallicRoughness(vec3 N, vec3 L, vec3 V, vec3 H, CookTorranceView view, vec3 base,
                       float metallic)
{
    float NoL = saturate(dot(N, L));
    float VoH = dot(V, H);
    float x = 1.0 - saturate(VoH);
    // D Vis N.L: bounded factors first, then D (as cookTorrance); min: fp16 overflow stops at
    // MAX_VALUE (inf * 0 would be NaN)
    float specular = min(smithVisNoL(NoL, view) * ggxPiD(N, H, view.alpha) * INV_PI, MAX_VALUE);
    // N.H > 0 and V.H > 0 (Walter et al.'s characteristic functions): H = 0 at V = -L reflects nothing
    specular = min(dot(N, H), VoH) > 0.0 ? specular : 0.0;
    return metallicRoughnessCombine(base, metallic, NoL * INV_PI, specular, (x * x) * (x * x) * x);
}
