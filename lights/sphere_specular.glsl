// Sphere light, specular incidence (Karis 2013): the point of the sphere nearest the reflected
// ray R = reflect(-V, N), and the point light's radiance times (alpha / alpha')^2 with
// alpha' = saturate(alpha + r / (2 dist)): the lobe widened by the sphere keeps its energy.
vec3 sphereSpecularL(vec3 P, vec3 N, vec3 V, vec3 position, float radius)
{
    vec3 toCentre = position - P;
    vec3 R = reflect(-V, N);
    vec3 toRay = dot(toCentre, R) * R - toCentre;
    // max: a ray through the centre leaves toRay = 0, and the centre is the nearest point
    return safeNormalize(toCentre + toRay * saturate(radius / max(length(toRay), MIN_DIVISOR)));
}

vec3 sphereSpecularRadiance(vec3 P, float alpha, vec3 position, float radius, vec3 color)
{
    float inv = sphereInvDistance(P, position, radius);
    // alpha > 0 (every lobe width is floored), so alpha' >= alpha > 0
    float widen = alpha / saturate(alpha + 0.5 * radius * inv);
    // min: an overflow stops at MAX_VALUE, so radiance * 0 stays 0 (inf * 0 is NaN)
    return min(color * (widen * widen) * inv * inv, MAX_VALUE);
}
