// Sphere light, diffuse incidence: the cap's form factor clipped by the horizon (Lagarde and
// de Rousiers 2014, eq. 18) over the point light's, for c = N.a the cosine of the centre and
// s = r / dist the sine of the cap's half-angle; written so that nothing cancels as s -> 0.
float sphereFormFactor(float c, float s)
{
    if (abs(c) >= s) return max(c, 0.0); // the whole cap above (or below) the horizon
    float cosSigma = sqrt((1.0 - s) * (1.0 + s));
    // max: sin(theta) >= cos(sigma) > 0 unless the fragment touches the sphere (s = 1)
    float sinTheta = max(sqrt((1.0 - c) * (1.0 + c)), MIN_DIVISOR);
    float y = clamp(-cosSigma * c / (s * sinTheta), -1.0, 1.0);
    float q = sinTheta * sqrt((1.0 - y) * (1.0 + y));
    // (atan(z) - s cos(sigma) q) / s^2, z = q s / cos(sigma), is z - (z - atan(z)) / s^2: for
    // z < 1/4 its series (to z^11, relative error 2e-7), where the direct form cancels
    float r = q / max(cosSigma, MIN_DIVISOR); // max: cos(sigma) = 0 when touching
    float z = r * s;
    float z2 = z * z;
    float rest = z < 0.25
        ? z - z * r * r * (1.0 / 3.0 - z2 * (0.2 - z2 * (1.0 / 7.0 - z2 * (1.0 / 9.0 - z2 / 11.0))))
        : (atan(q * s, cosSigma) - s * cosSigma * q) / (s * s);
    return saturate((c * acos(y) + rest) * INV_PI);
}

// L towards the centre a, tilted towards N until N.L is the form factor; 0 at the centre and
// for a sphere wholly below the horizon (a tangent L would round to N.L > 0 and light it)
vec3 sphereHorizonL(vec3 P, vec3 N, vec3 position, float radius)
{
    vec3 a = safeNormalize(position - P);
    float c = dot(N, a);
    float f = sphereFormFactor(c, sphereSine(P, position, radius));
    return (f * N + sqrt(1.0 - f * f) * safeNormalize(a - c * N)) * (dot(a, a) * float(f > 0.0));
}
