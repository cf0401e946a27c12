vec3 positionalRadiance(vec3 P, vec3 position, vec3 color)
{
    vec3 toLight = position - P;
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor); min: radiance * 0 stays 0
    // (inf * 0 is NaN)
    return min(color / max(dot(toLight, toLight), MIN_DISTANCE * MIN_DISTANCE), MAX_VALUE);
}
