// saturate(1 - (d / range)^4)^2 of d = |toLight|: 1 at d = 0, falling smoothly to 0 at
// d = range and 0 beyond (Karis 2013), from d^2 without a square root. max: a range
// under 1 cm counts as 1 cm (0 / 0 at range = 0); min(d^2, r^2) / r^2: the ratio stays
// <= 1, so its square never overflows
float rangeWindow(vec3 toLight, float range)
{
    float r = max(range, MIN_DISTANCE);
    float s2 = min(dot(toLight, toLight), r * r) / (r * r);
    float q = saturate(1.0 - s2 * s2);
    return q * q;
}
