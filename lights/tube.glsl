// Tube light: the capsule of the segment a-b swept by a ball of radius r, of radiance
// colour / (pi r^2 + pi r l / 2) over its surface (l = |b - a|; the capsule's mean projected
// area): far away, averaged over its orientations, it brings colour / d^2, and at l = 0 it is
// the sphere light of radius r.

// atan(y, x) for y >= 0, x > 0 that keeps its relative precision as y / x -> 0 (GLSL leaves
// atan's error unspecified; one driver is off by 5e-6 relative at 2e-6): t (1 - t^2 / 3 +
// t^4 / 5) below t = y / x = 1/32 (relative error under t^6 / 7 = 1.3e-10)
float tubeAtan(float y, float x)
{
    float t = y / x;
    float t2 = t * t;
    return t < 0.03125 ? t * (1.0 - t2 * (1.0 / 3.0 - 0.2 * t2)) : atan(y, x);
}
