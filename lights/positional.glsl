// Positional (omni) light (w = 1): L = LP.xyz - P, radiance = colour / d^2 (course 4.2).
// safeNormalize: a light at the fragment gives L = 0 (unlit), not normalize(0)
vec3 positionalL(vec3 P, vec3 position) { return safeNormalize(position - P); }
