// Sphere light: radiance colour / (pi r^2) over its surface, so that far away it brings
// colour / d^2, as a point light at its centre; dist = max(d, r): a fragment inside the sphere
// sees the hemisphere towards its centre, as one touching it. MIN_EMITTER_DISTANCE: a radius
// of 0 would make 1 / dist infinite (the floor is as small as the precision's 1 / dist^2
// allows). d = a.(position - P) with a the unit vector to the centre: d^2 would overflow
// fp16 past 256
float sphereInvDistance(vec3 P, vec3 position, float radius) { return 1.0 / max(dot(safeNormalize(position - P), position - P), max(radius, MIN_EMITTER_DISTANCE)); }

// colour / dist^2: (colour * inv) * inv, as 1 / dist^2 alone underflows fp16 past 128; min:
// radiance * 0 stays 0 (inf * 0 is NaN)
vec3 sphereRadiance(vec3 P, vec3 position, float radius, vec3 color)
{
    float inv = sphereInvDistance(P, position, radius);
    return min(color * inv * inv, MAX_VALUE);
}
