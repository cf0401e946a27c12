// Sphere light, diffuse incidence from its centre (Karis 2013): exact above the horizon.
// safeNormalize: a light centred on the fragment gives L = 0 (unlit), not normalize(0)
vec3 sphereL(vec3 P, vec3 position) { return safeNormalize(position - P); }
