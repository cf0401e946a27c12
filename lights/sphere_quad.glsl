// Sphere light by quadrature: n directions over the cap the sphere subtends, uniform in solid
// angle (a Fibonacci spiral: rings of equal area, successive samples a golden angle apart),
// each bringing colour / (pi r^2) times the cap's solid angle / n.
vec3 sphereSampleL(vec3 P, float k, float n, vec3 position, float radius)
{
    vec3 a = safeNormalize(position - P);
    float s = sphereSine(P, position, radius);
    // h = 1 - cos(theta) up to 1 - cos(sigma) = s^2 / (1 + cos(sigma)), which does not cancel
    float h = (k + 0.5) / n * s * s / (1.0 + sqrt((1.0 - s) * (1.0 + s)));
    float phi = 2.39996323 * k;
    // the frame of Duff et al. 2017 around a, with no branch and no division by 0
    float sgn = a.z >= 0.0 ? 1.0 : -1.0;
    float q = -1.0 / (sgn + a.z);
    float m = a.x * a.y * q;
    vec3 t = vec3(1.0 + sgn * a.x * a.x * q, sgn * m, -sgn * a.x);
    vec3 b = vec3(m, sgn + a.y * a.y * q, -a.y);
    // dot(a, a): a sphere centred on the fragment gives L = 0 (unlit)
    return (1.0 - h) * a + sqrt(h * (2.0 - h)) * dot(a, a) * (cos(phi) * t + sin(phi) * b);
}

// colour / dist^2 x 2 / (n (1 + cos(sigma))): Le x (solid angle) / n with r^2 cancelled
vec3 sphereSampleRadiance(vec3 P, float n, vec3 position, float radius, vec3 color)
{
    float s = sphereSine(P, position, radius);
    return sphereRadiance(P, position, radius, color) * (2.0 / (n * (1.0 + sqrt((1.0 - s) * (1.0 + s)))));
}
