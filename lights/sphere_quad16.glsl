// Sphere light by quadrature over 16 directions
vec3 sphereQuad16L(vec3 P, int k, vec3 position, float radius) { return sphereSampleL(P, float(k), 16.0, position, radius); }

vec3 sphereQuad16Radiance(vec3 P, vec3 position, float radius, vec3 color) { return sphereSampleRadiance(P, 16.0, position, radius, color); }
