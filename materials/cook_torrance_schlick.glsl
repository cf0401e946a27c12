// Fresnel, Schlick's approximation F0 + (1 - F0)(1 - V*H)^5.
float fresnel(float VoH, float f0)
{
    // VoH is clamped by the caller: pow5 of a negative base would be undefined
    float x = 1.0 - VoH;
    float x2 = x * x;
    return f0 + (1.0 - f0) * (x2 * x2 * x);
}
