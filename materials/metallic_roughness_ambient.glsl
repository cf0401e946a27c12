// What the metallic-roughness BRDF reflects of an ambient light, per unit of its irradiance:
// the Lambert part, (1 - metallic) base / pi (glTF defines no ambient light; this is
// three.js's RE_IndirectDiffuse_Physical without its specular albedo's share)
vec3 metallicRoughnessAmbient(vec3 base, float metallic)
{
    return ((1.0 - metallic) * INV_PI) * base;
}
