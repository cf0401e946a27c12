// No tone mapping: the display's range [0, 1] alone (what an 8-bit target does anyway).
vec3 toneMapClamp(vec3 x)
{
    return clamp(x, 0.0, 1.0);
}
