// Tube light, diffuse incidence at an end: the form factor of a ball's cap clipped by the
// horizon (Lagarde and de Rousiers 2014, eq. 18; the sphere light's, sphereFormFactor) over the
// point light's, for c = N.a the cosine of the ball's centre and s = r / dist the sine of the
// cap's half-angle; written so that nothing cancels as s -> 0.
float tubeEndFormFactor(float c, float s)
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
