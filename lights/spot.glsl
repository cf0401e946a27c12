// Spot light: a positional light in a cone around `direction` (course 4.2), its L and
// colour / d^2 the positional light's (positionalL, positionalRadiance). scale and offset
// from the CPU make smoothstep(cos(angle_max), cos(angle_min), dot(-L, direction)) a clamp
// of dot(-L, direction) * scale + offset, defined when the two angles are equal.
vec3 spotRadiance(vec3 P, vec3 L, vec3 position, vec3 direction, float scale, float offset,
        vec3 color)
{
    float t = saturate(dot(-L, direction) * scale + offset);
    // the point light's distance falloff times the cone's (Filament's getLight)
    return positionalRadiance(P, position, color) * (t * t * (3.0 - 2.0 * t));
}
