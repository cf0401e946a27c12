// Tube light by quadrature over the directions the capsule subtends. In the frame of its axis
// e, u towards the axis from P and w = e x u, a direction is L = cos(beta) (cos(alpha) e +
// sin(alpha) u) + sin(beta) w; the plane of P and the axis is the capsule's mirror, so it is
// |beta| <= beta_max(alpha) between its two extreme meridians, and the solid angle is
// d alpha d(sin beta). n rows of equal width in alpha span it, each holding one direction at a
// height in sin(beta) a golden ratio apart from the last (a rank-1 lattice) over the row's
// part above the horizon, weighted by its area (row width x that part's length in sin beta):
// a Riemann sum of the lit integral, which converges as n grows, and nothing is sampled below
// the horizon. Inside (or touching) the capsule P sees the hemisphere towards the segment's
// nearest point, as in the sphere light's convention. Angles along alpha are taken from the
// ball at a, so that a small capsule's extent does not cancel against its direction.

// sin(x) and asin(x) for x >= 0 that keep their relative precision as x -> 0, where GLSL holds
// sin only to an absolute 2^-11 (so a small ball's rim, sin(delta) against r / d, would be
// lost): the series x - x^3 / 6 + x^5 / 120 and x + x^3 / 6 + 3 x^5 / 40 below 1/32 (relative
// error under x^6 / 5040 and 5 x^6 / 112: 2e-13, 5e-11)
float tubeSin(float x)
{
    float x2 = x * x;
    return x < 0.03125 ? x * (1.0 - x2 * (1.0 / 6.0 - x2 / 120.0)) : sin(x);
}

float tubeAsin(float x)
{
    float x2 = x * x;
    return x < 0.03125 ? x * (1.0 + x2 * (1.0 / 6.0 + 0.075 * x2)) : asin(x);
}

// sin(beta_max) of a ball of angular radius rho (sine sr) on the meridian delta from its
// centre: sqrt(sr^2 - sin^2 delta) / cos(delta), 0 off the ball, as sqrt(sr - sin delta)
// sqrt(sr + sin delta): sr^2 underflows fp16 for a ball under 1/128 of its distance (a
// ball of r = 1e-3 at 2.5 has sr^2 = 1.6e-7, two bits of an fp16 subnormal); max: cos(delta)
// -> 0 at the rim of a hemisphere, where the numerator goes to 0 too
float tubeBallWidth(float delta, float rho, float sr)
{
    float sd = tubeSin(min(delta, 0.5 * PI));
    float width = sqrt(max(sr - sd, 0.0)) * sqrt(sr + sd) / max(cos(min(delta, 0.5 * PI)), MIN_DIVISOR);
    return delta < rho ? min(width, 1.0) : 0.0;
}

// the k-th of n directions from P (xyz) and its solid angle over the capsule's mean projected
// area pi r (r + l / 2) (w); w = 0 for P on the segment (no direction) and where the row lies
// below the horizon
vec4 tubeSample(vec3 P, vec3 N, float k, float n, vec3 a, vec3 b, float radius)
{
    vec3 e = safeNormalize(b - a);
    float len = dot(b - a, e);
    // a = b: any axis (the capsule is a ball)
    e = dot(e, e) > 0.5 ? e : vec3(0.0, 0.0, 1.0);
    // the frame of Duff et al. 2017 around e, with no branch and no division by 0: its first
    // vector stands in for u when P is on the axis
    float sgn = e.z >= 0.0 ? 1.0 : -1.0;
    float q = -1.0 / (sgn + e.z);
    vec3 side = vec3(1.0 + sgn * e.x * e.x * q, sgn * e.x * e.y * q, -sgn * e.x);
    vec3 toA = a - P;
    float x0 = dot(toA, e);
    vec3 foot = toA - x0 * e;
    vec3 u = safeNormalize(foot);
    u = dot(u, u) > 0.5 ? u : side;
    vec3 w = cross(e, u);
    // distances as u.v with u = v / |v|: v.v would overflow fp16 past 256
    float h = dot(u, foot);
    vec3 toNear = toA + (clamp(0.0, x0, x0 + len) - x0) * e;
    float dNear = dot(safeNormalize(toNear), toNear);
    vec3 ua = safeNormalize(toA);
    vec3 ub = safeNormalize(b - P);
    // each ball's sine r / d; max: P at an end (inside, so unused) would divide 0 by 0
    float sa = min(radius / max(dot(ua, toA), MIN_DIVISOR), 1.0);
    float sb = min(radius / max(dot(ub, b - P), MIN_DIVISOR), 1.0);
    bool inside = dNear <= radius;
    // the meridian of a (of the nearest point inside), and b's from it: minus the angle between
    // them, from its sine and cosine (exact at a = b; no acos of a cosine past 1); the sine as
    // |ua x (b - a)| / |b - P|, as ua x ub of two nearly equal unit vectors is their rounding
    // (a short tube: 2.5 % at l = 4e-6, 1 away); max: P at b (inside, so unused) is 0 / 0
    vec3 centre = inside ? toNear : toA;
    // max: P on the segment has centre = 0, and atan(0, 0) is undefined (P is unlit there)
    float alphaA = atan(max(dot(centre, u), MIN_DIVISOR), dot(centre, e));
    float toB = inside ? 0.0 : -tubeAtan(length(cross(ua, b - a)) / max(dot(ub, b - P), MIN_DIVISOR), dot(ua, ub));
    float rhoA = inside ? 0.5 * PI : tubeAsin(sa);
    float rhoB = inside ? 0.5 * PI : tubeAsin(sb);
    sa = inside ? 1.0 : sa;
    sb = inside ? 1.0 : sb;
    // the row: the capsule spans alpha - alphaA in [lo, lo + span]
    float lo = min(-rhoA, toB - rhoB);
    float span = max(max(rhoA, toB + rhoB) - lo, 0.0);
    // rows at Chebyshev nodes, denser towards the span's ends, where the outline's width goes
    // to 0 as a square root (a ball's rim): x = -cos(theta) at theta = (k + 1/2) pi / n, row
    // width span pi sin(theta) / (2 n), which sums a semicircle exactly (so a ball, a = b, is
    // its exact solid angle: the point light's limit), where rows of equal width would not
    float theta = (k + 0.5) / n * PI;
    float t = lo + 0.5 * span * (1.0 - cos(theta));
    float alpha = alphaA + t;
    float s = max(tubeBallWidth(abs(t), rhoA, sa), tubeBallWidth(abs(t - toB), rhoB, sb));
    // the cylinder, seen from outside its infinite tube between the rays touching it at its
    // two ends: sin(beta_max) = sigma sin(alpha) / sqrt(sigma^2 sin^2(alpha) + 1 - sigma^2),
    // sigma = r / h; each touching ray's meridian from its ball's, at cosine c and sine
    // sin(alpha) of the ball's centre, is atan(-c s^2, sin(alpha) (1 - s^2))
    // max: P on the axis has h = 0; min: sigma >= 1 (P within the infinite tube) sees no
    // cylinder, and sigma^2 must not overflow fp16
    float sigma = min(radius / max(h, MIN_DIVISOR), 1.0);
    float cylLo = toB + atan(-dot(ub, e) * sb * sb, dot(ub, u) * (1.0 - sb * sb));
    float cylHi = atan(-dot(ua, e) * sa * sa, dot(ua, u) * (1.0 - sa * sa));
    float sinAlpha = sin(alpha);
    float cylinder = sigma * sinAlpha * inversesqrt(max(sigma * sigma * sinAlpha * sinAlpha + (1.0 - sigma) * (1.0 + sigma), MIN_DIVISOR));
    bool onCylinder = !inside && sigma < 1.0 && len > 0.0 && t >= cylLo && t <= cylHi;
    s = onCylinder ? max(s, cylinder) : s;
    // the horizon on this meridian: N.L = A cos(beta) + B sin(beta) >= 0 keeps sin(beta) in
    // [-A / R, 1] for B >= 0, in [-1, A / R] for B < 0 (R = |(A, B)|); max: a zero normal has
    // R = 0 (and sees nothing: its BRDF's N.L is 0)
    vec3 toward = cos(alpha) * e + sinAlpha * u;
    float ah = dot(N, toward);
    float bh = dot(N, w);
    float c = ah / max(length(vec2(ah, bh)), MIN_DIVISOR);
    float low = max(-s, bh >= 0.0 ? -c : -1.0);
    float high = max(min(s, bh >= 0.0 ? 1.0 : c), low);
    float height = mix(low, high, fract(0.5 + 0.61803399 * k));
    vec3 L = sqrt((1.0 - height) * (1.0 + height)) * toward + height * w;
    // the row's area over pi r (r + l / 2), as (row width / (pi (r + l / 2))) ((high - low) / r)
    // so that no r^2 underflows fp16; max: r and r + l / 2 may round to 0 in fp16 (s is 0 then);
    // min: a capsule far thinner than 1 cm around P stops at MAX_VALUE (inf * 0 is NaN)
    float weight = span * sin(theta) / (2.0 * n * max(radius + 0.5 * len, MIN_DIVISOR)) * ((high - low) / max(radius, MIN_DIVISOR));
    return vec4(L, min(weight, MAX_VALUE) * float(dNear > 0.0));
}

vec3 tubeSampleL(vec3 P, vec3 N, float k, float n, vec3 a, vec3 b, float radius) { return tubeSample(P, N, k, n, a, b, radius).xyz; }

// min: radiance * 0 stays 0 (inf * 0 is NaN)
vec3 tubeSampleRadiance(vec3 P, vec3 N, float k, float n, vec3 a, vec3 b, float radius, vec3 color) { return min(color * tubeSample(P, N, k, n, a, b, radius).w, MAX_VALUE); }
