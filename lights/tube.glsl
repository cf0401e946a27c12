// Tube light: the capsule of the segment a-b swept by a ball of radius r, of radiance
// colour / (pi r^2 + pi r l / 2) over its surface (l = |b - a|; the capsule's mean projected
// area): far away, averaged over its orientations, it brings colour / d^2, and at l = 0 it is
// the sphere light of radius r.

// atan(y, x) for y >= 0 that keeps its relative precision as y / x -> 0+ (GLSL leaves atan's
// error unspecified; one driver is off by 5e-6 relative at 2e-6): t (1 - t^2 / 3 + t^4 / 5)
// for x > 0 and t = y / x below 1/32 (relative error under t^6 / 7 = 1.3e-10), else atan:
// x <= 0 is an angle past 90 degrees, where the series does not hold (max: x = 0 would
// divide by 0; that t is not used)
float tubeAtan(float y, float x)
{
    float t = y / max(x, MIN_DIVISOR);
    float t2 = t * t;
    return x > 0.0 && t < 0.03125 ? t * (1.0 - t2 * (1.0 / 3.0 - 0.2 * t2)) : atan(y, x);
}
