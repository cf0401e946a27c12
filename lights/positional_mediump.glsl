// Positional (omni) light (w = 1): L = LP.xyz - P, radiance falls with 1/d^2 (course 4.2).
// mediump form: fp16 cannot square a distance past 256 (positional.glsl is the highp form).
vec3 positionalL(vec3 P, vec3 lightPosition, vec3 color)
{
    // safeNormalize: a light at the fragment gives L = 0 (unlit), not normalize(0)
    return safeNormalize(lightPosition - P);
}

vec3 positionalRadiance(vec3 L, vec3 P, vec3 lightPosition, vec3 color)
{
    // d = L.toLight, not sqrt(d^2): d^2 overflows fp16 (mediump) past d = 256
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor)
    float inv = 1.0 / max(dot(L, lightPosition - P), MIN_DISTANCE);
    // (color * inv) * inv: 1/d^2 alone underflows fp16 past d = 128
    // min: an overflow stops at the largest float, so radiance * 0 stays 0 (inf * 0 is NaN)
    return min((color * inv) * inv, MAX_VALUE);
}
