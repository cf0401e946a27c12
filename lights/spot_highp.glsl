vec3 spotRadiance(vec3 P, vec3 L, vec3 position, vec3 direction, float scale, float offset, vec3 color)
{
    vec3 toLight = position - P;
    float t = saturate(dot(-L, direction) * scale + offset);
    // max and min as positionalRadiance
    float falloff = t * t * (3.0 - 2.0 * t) / max(dot(toLight, toLight), MIN_DISTANCE * MIN_DISTANCE);
    return min(color * falloff, MAX_VALUE);
}
