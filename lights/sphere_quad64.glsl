// Sphere light by quadrature over 64 directions
vec3 sphereQuad64L(vec3 P, int k, vec3 position, float radius) { return sphereSampleL(P, float(k), 64.0, position, radius); }

vec3 sphereQuad64Radiance(vec3 P, vec3 position, float radius, vec3 color) { return sphereSampleRadiance(P, 64.0, position, radius, color); }
