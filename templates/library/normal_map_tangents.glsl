// A normal map's texel turned into camera space by the mesh's frame: glTF's
// n = (2 texel - 1) * (scale, scale, 1) along the interpolated tangent T, bitangent B (glTF's
// cross(normal, tangent) * tangent.w) and normal N, as three.js does with vertex tangents
vec3 tangentNormal(vec3 N, vec3 T, vec3 B, vec3 texel, float scale)
{
    vec3 n = vec3((texel.xy * 2.0 - 1.0) * scale, texel.z * 2.0 - 1.0);
    return safeNormalize(mat3(T, B, N) * n);
}
