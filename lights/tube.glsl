// Tube light: the capsule of the segment a-b swept by a ball of radius r, of radiance
// colour / (pi r^2 + pi r l / 2) over its surface (l = |b - a|; the capsule's mean projected
// area): far away, averaged over its orientations, it brings colour / d^2, and at l = 0 it is
// the sphere light of radius r.
