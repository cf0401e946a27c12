// Positional (omni) light (w = 1): L = LP.xyz - P, radiance falls with 1/d^2 (course 4.2).
// mediump form: fp16 cannot square a distance past 256 (positional.glsl is the highp form).
IncidentLight positionalLight(vec3 P, vec3 lightPosition, vec3 color)
{
    vec3 toLight = lightPosition - P;
    IncidentLight light;
    // safeNormalize: a light at the fragment gives L = 0 (unlit), not normalize(0)
    light.L = safeNormalize(toLight);
    // d = L.toLight, not sqrt(d^2): d^2 overflows fp16 (mediump) past d = 256
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor)
    float inv = 1.0 / max(dot(light.L, toLight), MIN_DISTANCE);
    // (color * inv) * inv: 1/d^2 alone underflows fp16 past d = 128
    // min: an overflow stops at the largest float, so radiance * 0 stays 0 (inf * 0 is NaN)
    light.radiance = min((color * inv) * inv, MAX_VALUE);
    return light;
}
