// A normal map's texel turned into camera space: glTF's n = (2 texel - 1) * (scale, scale, 1)
// in the cotangent frame at the fragment (Schueler 2013, "Normal Mapping Without Precomputed
// Tangents"), T and B along +u and +v from screen-space derivatives of the position P and the
// texcoords uv, scaled alike by the larger of their lengths (three.js's getTangentFrame builds
// the same frame). A mapping whose uv or position does not change across the pixel has no
// frame: N is kept.
vec3 perturbNormal(vec3 N, vec3 P, vec2 uv, vec3 texel, float scale)
{
    vec3 dPdx = dFdx(P);
    vec3 dPdy = dFdy(P);
    vec2 dUVdx = dFdx(uv);
    vec2 dUVdy = dFdy(uv);
    // each pair divided by its largest component (the frame is the same under any scale of
    // either): the squares below then neither underflow nor overflow, in fp16 too
    vec3 p = max(abs(dPdx), abs(dPdy));
    vec2 t = max(abs(dUVdx), abs(dUVdy));
    float sizeP = max(max(p.x, p.y), p.z);
    float sizeUV = max(t.x, t.y);
    if (sizeP == 0.0 || sizeUV == 0.0)
    {
        return N;
    }
    vec3 dPdyPerp = cross(dPdy / sizeP, N);
    vec3 dPdxPerp = cross(N, dPdx / sizeP);
    dUVdx /= sizeUV;
    dUVdy /= sizeUV;
    vec3 T = dPdyPerp * dUVdx.x + dPdxPerp * dUVdy.x;
    vec3 B = dPdyPerp * dUVdx.y + dPdxPerp * dUVdy.y;
    float size = max(dot(T, T), dot(B, B));
    vec3 n = vec3((texel.xy * 2.0 - 1.0) * scale, texel.z * 2.0 - 1.0);
    // (T, B, N sqrt(size)) is the frame of unit-scaled T and B times sqrt(size): the same
    // direction once normalised
    return size > 0.0 ? safeNormalize(mat3(T, B, N * sqrt(size)) * n) : N;
}
