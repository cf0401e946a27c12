// Fresnel, the exact dielectric equation (Cook & Torrance 1982) for the index
// of refraction eta = (1 + sqrtF0) / (1 - sqrtF0).
float fresnel(float VoH, float f0)
{
    // min: F0 = 1 is a perfect mirror, eta = inf; stop just below it
    float r = min(sqrt(f0), 0.9999);
    float eta = (1.0 + r) / (1.0 - r);
    float c = VoH;
    float g = sqrt(eta * eta + c * c - 1.0);
    float gm = g - c;
    float gp = g + c;
    float t = (c * gp - 1.0) / (c * gm + 1.0);
    return 0.5 * (gm * gm) / (gp * gp) * (1.0 + t * t);
}
