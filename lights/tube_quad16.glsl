// Tube light by quadrature over 16 directions
vec3 tubeQuad16L(vec3 P, vec3 N, int k, vec3 a, vec3 b, float radius) { return tubeSampleL(P, N, float(k), 16.0, a, b, radius); }

vec3 tubeQuad16Radiance(vec3 P, vec3 N, int k, vec3 a, vec3 b, float radius, vec3 color) { return tubeSampleRadiance(P, N, float(k), 16.0, a, b, radius, color); }
