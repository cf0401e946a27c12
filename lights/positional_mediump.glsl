vec3 positionalRadiance(vec3 P, vec3 position, vec3 color)
{
    vec3 toLight = position - P;
    // d = L.toLight: d^2 would overflow fp16 past d = 256; max: 1/d^2 stays finite at d = 0
    // (Filament's 1 cm floor); (colour * inv) * inv: 1/d^2 alone underflows fp16 past
    // d = 128; min: radiance * 0 stays 0 (inf * 0 is NaN)
    float inv = 1.0 / max(dot(safeNormalize(toLight), toLight), MIN_DISTANCE);
    return min(color * inv * inv, MAX_VALUE);
}
