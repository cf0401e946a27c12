// Spot light: a positional light in a cone around `direction` (course 4.2). scale and
// offset from the CPU make smoothstep(cos(angle_max), cos(angle_min), dot(-L, direction))
// a clamp of dot(-L, direction) * scale + offset, defined when the two angles are equal.
// safeNormalize: a light at the fragment gives L = 0 (unlit), not normalize(0)
vec3 spotL(vec3 P, vec3 position) { return safeNormalize(position - P); }
