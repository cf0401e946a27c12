// Filament's direct light (and older three.js's): the specular's Fresnel as the
// implementation notes', F = F0 + (1 - F0) schlick with F0 = lerp(0.04, base, metallic), and a
// diffuse c_diff / pi with no 1 - F factor (4 % brighter than glTF's at normal incidence on a
// dielectric)
vec3 metallicRoughnessCombine(vec3 base, float metallic, float diffuse, float specular,
                              float schlick)
{
    vec3 f0 = vec3(0.04 * (1.0 - metallic)) + metallic * base; // not mix: see the definition's
    return ((1.0 - metallic) * diffuse) * base + (f0 + (1.0 - f0) * schlick) * specular;
}
