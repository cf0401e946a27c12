// Tube light: its solid angle, as half a ball of radius r at each end and the cylinder as a
// line of width 2r. Along the axis (unit e) a point X at coordinate x from the foot of P's
// perpendicular, at distance h from P, is seen at phi = atan(x / h).

// 1 / max(|v|, r): inside a ball the fragment sees the hemisphere towards it, as the sphere
// light's; MIN_EMITTER_DISTANCE: r = 0 would divide by 0 (the floor is as small as the
// precision's 1 / |v|^2 allows); |v| as u.v with u = v / |v|: v.v would overflow fp16 past 256
float tubeInvDistance(vec3 v, float radius) { return 1.0 / max(dot(safeNormalize(v), v), max(radius, MIN_EMITTER_DISTANCE)); }

// the ends' share of the emitter, (pi r^2 / 2) / (pi r^2 + pi r l / 2) = 1 / (2 + l / r);
// max: r may round to 0 in fp16, and l / 0 with l = 0 is NaN
float tubeEndShare(float radius, float len) { return 1.0 / (2.0 + len / max(radius, MIN_DIVISOR)); }

// the line's share, its width 2r over the mean projected area: 2r / (pi r^2 + pi r l / 2) =
// 4 / (pi (2r + l)); max: 2r + l may round to 0 in fp16
float tubeLineShare(float radius, float len) { return 4.0 * INV_PI / max(2.0 * radius + len, MIN_DIVISOR); }

// x0 = e.(a - P) and x1 = x0 + l, the ends' axis coordinates, and h, P's distance to the axis
// floored at r (MIN_EMITTER_DISTANCE where r = 0: the thin line's 1 / h stays finite; |foot|
// as u.foot, see tubeInvDistance); a = b leaves e = 0, x0 = x1 = 0: no line
vec3 tubeLine(vec3 P, vec3 a, vec3 b, float radius)
{
    vec3 e = safeNormalize(b - a);
    vec3 toA = a - P;
    float x0 = dot(toA, e);
    vec3 foot = toA - x0 * e;
    return vec3(x0, x0 + dot(b - a, e), max(dot(safeNormalize(foot), foot), max(radius, MIN_EMITTER_DISTANCE)));
}

// psi - sin(psi) cos(psi) for psi in [0, pi/2]: below 1/4 its series (to psi^9, relative error
// below 1e-9), where the direct form cancels
float tubeTail(float psi)
{
    float p2 = psi * psi;
    return psi < 0.25
        ? psi * p2 * (2.0 / 3.0 - p2 * (2.0 / 15.0 - p2 * (4.0 / 315.0 - p2 * (2.0 / 2835.0))))
        : psi - 0.5 * sin(2.0 * psi);
}

// The axis length l = |b - a| as e.(b - a) (e = unit(b - a)): x1 - x0 loses l's precision
// where |x0| >> l, a short tube far away (l = 4e-6 at 1: 3 % in float32)
float tubeLength(vec3 a, vec3 b) { return dot(safeNormalize(b - a), b - a); }

// (sin, cos, 1 / D) of phi = atan(x, h) for x >= 0 and h > 0, D = |(x, h)|: x / m and h / m
// over |(x, h)| / m, m = max(x, h), as x^2 + h^2 overflows fp16 past 256
vec3 tubeEndAngle(float x, float h)
{
    float m = max(x, h);
    vec2 v = vec2(x, h) / m;
    float inv = inversesqrt(dot(v, v));
    return vec3(v * inv, inv / m);
}

// (Q(phi1) - Q(phi0), sin(phi1) - sin(phi0), sin^2(phi1) - sin^2(phi0)) with Q = phi +
// sin(phi) cos(phi), phi = atan(x, h), for the segment x0 <= x1 = x0 + l, written so that
// nothing cancels. With s = |sin(phi)|, c = cos(phi) at each end: ends on either side of
// the foot add their halves, Q(|phi|) and s; on one side the segment subtends delta =
// |phi1 - phi0|, of sine l h / (D0 D1) = (l / max D) max c and cosine c0 c1 + s0 s1, and
// sin(phi1) - sin(phi0) = sin(delta) (s0 c1 + s1 c0) / (s0 + s1), Q1 - Q0 = delta w + (1 - w)
// (delta - sin(delta)) with w = 1 - cos(psi0 + psi1) = k0 + s0 k1 + c0 c1, psi = pi/2 - |phi|
// the angle to the axis and k = 1 - s = c^2 / (1 + s). (The ends' 1 - cos(psi), each near 1,
// subtracted for a short tube: +0.95 % at r = 1e-6, l = 4r, 1 away.) max: s0 + s1 = 0 only
// at l = 0, where sin(delta) = 0
vec3 tubeLineAngles(float x0, float x1, float len, float h)
{
    vec3 e0 = tubeEndAngle(abs(x0), h);
    vec3 e1 = tubeEndAngle(abs(x1), h);
    float sinDelta = len * min(e0.z, e1.z) * max(e0.y, e1.y);
    float delta = tubeAtan(sinDelta, e0.y * e1.y + e0.x * e1.x);
    float w = e0.y * e0.y / (1.0 + e0.x) + e0.x * e1.y * e1.y / (1.0 + e1.x) + e0.y * e1.y;
    vec2 side = vec2(delta * w + (1.0 - w) * 2.0 * tubeTail(0.5 * delta),
                     sinDelta * (e0.x * e1.y + e1.x * e0.y) / max(e0.x + e1.x, MIN_DIVISOR));
    vec2 across = vec2(tubeAtan(abs(x0), h) + e0.x * e0.y + tubeAtan(abs(x1), h) + e1.x * e1.y, e0.x + e1.x);
    vec2 angles = x0 < 0.0 && x1 > 0.0 ? across : side;
    return vec3(angles, angles.y * ((x0 < 0.0 ? -e0.x : e0.x) + (x1 < 0.0 ? -e1.x : e1.x)));
}

// Le / colour times the tube's solid angle: (1 / (2 + l / r)) / d^2 for each end, and for the
// line 4 / (pi (2r + l)) times the integral of sin(theta) / |X|^2 = h / |X|^3 along it,
// (sin(phi1) - sin(phi0)) / h
float tubeSolidAngle(vec3 P, vec3 a, vec3 b, float radius)
{
    vec3 line = tubeLine(P, a, b, radius);
    float len = tubeLength(a, b);
    float ia = tubeInvDistance(a - P, radius);
    float ib = tubeInvDistance(b - P, radius);
    return tubeEndShare(radius, len) * (ia * ia + ib * ib)
        + tubeLineShare(radius, len) * max(tubeLineAngles(line.x, line.y, len, line.z).y, 0.0) / line.z;
}

// colour x tubeSolidAngle; min: radiance * 0 stays 0 (inf * 0 is NaN)
vec3 tubeRadiance(vec3 P, vec3 a, vec3 b, float radius, vec3 color) { return min(color * tubeSolidAngle(P, a, b, radius), MAX_VALUE); }
