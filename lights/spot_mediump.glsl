vec3 spotRadiance(vec3 P, vec3 L, vec3 position, vec3 direction, float scale, float offset, vec3 color)
{
    float t = saturate(dot(-L, direction) * scale + offset);
    // d = L.(position - P), max, min and the order of the products as positionalRadiance
    float inv = 1.0 / max(dot(L, position - P), MIN_DISTANCE);
    return min(color * (t * t * (3.0 - 2.0 * t)) * inv * inv, MAX_VALUE);
}
