// Spot light: a positional light in a cone around `direction` (course 4.2).
// cone = (scale, offset) from the CPU, so that t = smoothstep(cos(angle_max),
// cos(angle_min), dot(-L, direction)) stays defined when the two angles are equal.
// mediump form: fp16 cannot square a distance past 256 (spot.glsl is the highp form).
vec3 spotL(vec3 P, vec3 lightPosition, vec3 direction, vec2 cone, vec3 color)
{
    // safeNormalize: a light at the fragment gives L = 0 (unlit), not normalize(0)
    return safeNormalize(lightPosition - P);
}

vec3 spotRadiance(vec3 L, vec3 P, vec3 lightPosition, vec3 direction, vec2 cone, vec3 color)
{
    float t = clamp(dot(-L, direction) * cone.x + cone.y, 0.0, 1.0);
    // d = L.toLight, not sqrt(d^2): d^2 overflows fp16 (mediump) past d = 256
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor)
    float inv = 1.0 / max(dot(L, lightPosition - P), MIN_DISTANCE);
    // (... * inv) * inv: 1/d^2 alone underflows fp16 past d = 128
    // min: an overflow stops at the largest float, so radiance * 0 stays 0 (inf * 0 is NaN)
    return min((color * (t * t * (3.0 - 2.0 * t)) * inv) * inv, MAX_VALUE);
}
