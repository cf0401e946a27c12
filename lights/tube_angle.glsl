// Tube light: its solid angle, as half a ball of radius r at each end and the cylinder as a
// line of width 2r. Along the axis (unit e) a point X at coordinate x from the foot of P's
// perpendicular, at distance h from P, is seen at phi = atan(x / h).

// 1 / max(|v|, r, 1 cm) (a point light's floor); |v| as u.v with u = v / |v|: v.v would
// overflow fp16 past 256
float tubeInvDistance(vec3 v, float radius) { return 1.0 / max(dot(safeNormalize(v), v), max(radius, MIN_DISTANCE)); }

// the ends' share of the emitter, (pi r^2 / 2) / (pi r^2 + pi r l / 2) = 1 / (2 + l / r);
// max: r may round to 0 in fp16, and l / 0 with l = 0 is NaN
float tubeEndShare(float radius, float len) { return 1.0 / (2.0 + len / max(radius, MIN_DIVISOR)); }

// the line's share, its width 2r over the mean projected area: 2r / (pi r^2 + pi r l / 2) =
// 4 / (pi (2r + l)); max: 2r + l may round to 0 in fp16
float tubeLineShare(float radius, float len) { return 4.0 * INV_PI / max(2.0 * radius + len, MIN_DIVISOR); }

// x0 = e.(a - P) and x1 = x0 + l, the ends' axis coordinates, and h, P's distance to the axis
// floored at max(r, 1 cm) (the thin line's 1 / h stays finite; |foot| as u.foot, see
// tubeInvDistance); a = b leaves e = 0, x0 = x1 = 0: no line
vec3 tubeLine(vec3 P, vec3 a, vec3 b, float radius)
{
    vec3 e = safeNormalize(b - a);
    vec3 toA = a - P;
    float x0 = dot(toA, e);
    vec3 foot = toA - x0 * e;
    return vec3(x0, x0 + dot(b - a, e), max(dot(safeNormalize(foot), foot), max(radius, MIN_DISTANCE)));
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

// (Q(phi1) - Q(phi0), sin(phi1) - sin(phi0)) with Q = phi + sin(phi) cos(phi), for x0 <= x1:
// each end written from psi = pi/2 - |phi|, its angle to the axis, as sign(x) (pi/2 - tail)
// and sign(x) (1 - (1 - cos psi)), so that two ends far along the axis do not cancel
vec2 tubeLineAngles(float x0, float x1, float h)
{
    float s0 = x0 < 0.0 ? -1.0 : 1.0;
    float s1 = x1 < 0.0 ? -1.0 : 1.0;
    float p0 = atan(h, abs(x0));
    float p1 = atan(h, abs(x1));
    // 1 - cos(psi) = 2 sin^2(psi / 2), which does not cancel as psi -> 0
    float k0 = 2.0 * sin(0.5 * p0) * sin(0.5 * p0);
    float k1 = 2.0 * sin(0.5 * p1) * sin(0.5 * p1);
    return (s1 - s0) * vec2(0.5 * PI, 1.0) - vec2(s1 * tubeTail(p1) - s0 * tubeTail(p0), s1 * k1 - s0 * k0);
}

// Le / colour times the tube's solid angle: (1 / (2 + l / r)) / d^2 for each end, and for the
// line 4 / (pi (2r + l)) times the integral of sin(theta) / |X|^2 = h / |X|^3 along it,
// (sin(phi1) - sin(phi0)) / h
float tubeSolidAngle(vec3 P, vec3 a, vec3 b, float radius)
{
    vec3 line = tubeLine(P, a, b, radius);
    float len = line.y - line.x;
    float ia = tubeInvDistance(a - P, radius);
    float ib = tubeInvDistance(b - P, radius);
    return tubeEndShare(radius, len) * (ia * ia + ib * ib)
        + tubeLineShare(radius, len) * max(tubeLineAngles(line.x, line.y, line.z).y, 0.0) / line.z;
}

// colour x tubeSolidAngle; min: radiance * 0 stays 0 (inf * 0 is NaN)
vec3 tubeRadiance(vec3 P, vec3 a, vec3 b, float radius, vec3 color) { return min(color * tubeSolidAngle(P, a, b, radius), MAX_VALUE); }
