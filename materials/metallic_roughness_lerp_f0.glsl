// Appendix B's implementation notes (and Khronos's Sample Viewer): one Fresnel of F0 =
// lerp(0.04, base, metallic), F = F0 + (1 - F0) schlick, the diffuse of c_diff = (1 - metallic)
// base times 1 - F. The same as the definition at metallic 0 and 1, not between.
vec3 metallicRoughnessCombine(vec3 base, float metallic, float diffuse, float specular,
                              float schlick)
{
    vec3 f0 = vec3(0.04 * (1.0 - metallic)) + metallic * base; // not mix: see the definition's
    vec3 F = f0 + (1.0 - f0) * schlick;
    return (1.0 - F) * ((1.0 - metallic) * diffuse) * base + F * specular;
}
