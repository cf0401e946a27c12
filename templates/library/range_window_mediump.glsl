// saturate(1 - (d / range)^4)^2 of d = |toLight|: 1 at d = 0, falling smoothly to 0 at
// d = range and 0 beyond (Karis 2013). d = L.toLight: d^2 would overflow fp16 past
// d = 256; max: a range under 1 cm counts as 1 cm (0 / 0 at range = 0); min(d, r) / r:
// the ratio stays <= 1 without forming d / r, which overflows when r is small
float rangeWindow(vec3 toLight, float range)
{
    float r = max(range, MIN_DISTANCE);
    float s = min(dot(safeNormalize(toLight), toLight), r) / r;
    float s2 = s * s;
    float q = saturate(1.0 - s2 * s2);
    return q * q;
}
