// Appendix B's definition: mix(dielectric, metal, metallic) with
//   dielectric = fresnel_mix(ior 1.5): (1 - Fd) diffuse + Fd specular, Fd = 0.04 + 0.96 schlick,
//   metal = conductor_fresnel(base): (base + (1 - base) schlick) specular;
// schlick = (1 - V.H)^5
vec3 metallicRoughnessCombine(vec3 base, float metallic, float diffuse, float specular,
                              float schlick)
{
    float dielectricF = 0.04 + 0.96 * schlick;
    vec3 dielectric = vec3((1.0 - dielectricF) * diffuse) * base + vec3(dielectricF * specular);
    vec3 metal = (base + (1.0 - base) * schlick) * specular;
    // (1 - m) a + m b, not mix(a, b, m): a + m (b - a) leaves a rounding of a at m = 1
    return (1.0 - metallic) * dielectric + metallic * metal;
}
