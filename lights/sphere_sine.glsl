// Sphere light: s = sin(sigma) = r / dist, the sine of the cap's half-angle; min: r * (1 / r)
// may round past 1, and sqrt(1 - s^2) would then be NaN
float sphereSine(vec3 P, vec3 position, float radius) { return min(radius * sphereInvDistance(P, position, radius), 1.0); }
