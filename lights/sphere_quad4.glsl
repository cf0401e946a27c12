// Sphere light by quadrature over 4 directions
vec3 sphereQuad4L(vec3 P, int k, vec3 position, float radius) { return sphereSampleL(P, float(k), 4.0, position, radius); }

vec3 sphereQuad4Radiance(vec3 P, vec3 position, float radius, vec3 color) { return sphereSampleRadiance(P, 4.0, position, radius, color); }
