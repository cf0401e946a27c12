// Tube light, diffuse incidence: its irradiance over colour x tubeSolidAngle, the mean cosine
// over the tube. Half a sphere light's horizon-clipped form factor at each end, and the line
// of width 2r clipped to the horizon N.X >= 0 first: its Lambert integral of h (N.X) / |X|^4
// along the axis is (N.foot (Q1 - Q0) / h^2 + N.e h (1 / D0^2 - 1 / D1^2)) / 2, D^2 = h^2 + x^2,
// and h (1 / D0^2 - 1 / D1^2) = (sin^2(phi1) - sin^2(phi0)) / h
float tubeMeanCosine(vec3 P, vec3 N, vec3 a, vec3 b, float radius)
{
    vec3 e = safeNormalize(b - a);
    vec3 toA = a - P;
    vec3 line = tubeLine(P, a, b, radius);
    float len = tubeLength(a, b);
    float h = line.z;
    float nf = dot(N, toA - line.x * e);
    float ne = dot(N, e);
    // the crossing x = -N.foot / N.e; max / min: the divisor kept from 0 with its sign, so
    // that a line parallel to the horizon falls wholly on one side
    float xc = -nf / (ne >= 0.0 ? max(ne, MIN_DIVISOR) : min(ne, -MIN_DIVISOR));
    float lo = ne >= 0.0 ? clamp(xc, line.x, line.y) : line.x;
    float hi = ne >= 0.0 ? line.y : clamp(xc, line.x, line.y);
    // the clipped length from the whole one, as hi - lo loses its precision where |lo| >> len
    vec3 angles = tubeLineAngles(lo, hi, len - (lo - line.x) - (line.y - hi), h);
    float side = nf / (h * h) * angles.x + ne * angles.z / h;
    float ia = tubeInvDistance(toA, radius);
    float ib = tubeInvDistance(b - P, radius);
    // each ball's sine r / dist; min: r * (1 / r) may round past 1, and sqrt(1 - s^2) would
    // then be NaN
    float fa = tubeEndFormFactor(dot(N, safeNormalize(toA)), min(radius * ia, 1.0));
    float fb = tubeEndFormFactor(dot(N, safeNormalize(b - P)), min(radius * ib, 1.0));
    float irradiance = tubeEndShare(radius, len) * (fa * ia * ia + fb * ib * ib)
        + tubeLineShare(radius, len) * 0.5 * max(side, 0.0);
    // max: the solid angle may round to 0 in fp16 far away (0/0 is NaN)
    return saturate(irradiance / max(tubeSolidAngle(P, a, b, radius), MIN_DIVISOR));
}

// L towards the segment's nearest point, tilted towards N until N.L is the mean cosine; 0 for a
// tube wholly below the horizon and for P on the segment
vec3 tubeHorizonL(vec3 P, vec3 N, vec3 a, vec3 b, float radius)
{
    vec3 toward = tubeNearestL(P, a, b);
    float f = tubeMeanCosine(P, N, a, b, radius);
    vec3 across = toward - dot(N, toward) * N;
    across -= dot(N, across) * N;
    return (f * N + sqrt(1.0 - f * f) * safeNormalize(across)) * (dot(toward, toward) * float(f > 0.0));
}
