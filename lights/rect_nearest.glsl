// Rectangle light, representative point (Karis 2013): the point of the rectangle nearest the ray
// from P along dir, where the ray meets its plane clamped into it; a ray that leaves the plane or
// runs along it meets it far away, so the clamp takes the edge that way. min: t stays finite
// (t x 0 would be NaN at inf); max: a ray parallel to the plane divides by 0
vec3 rectNearestL(vec3 P, vec3 dir, vec3 position, vec3 u, vec3 v)
{
    vec3 c = position - P;
    vec3 m = rectNormal(u, v);
    float t = min(max(-dot(c, m), 0.0) / max(-dot(dir, m), MIN_DIVISOR), MAX_VALUE);
    vec3 eu = safeNormalize(u);
    vec3 ev = safeNormalize(v);
    // the hit point's coordinates on the half-axes, clamped to their lengths
    float x = clamp(t * dot(dir, eu) - dot(c, eu), -dot(eu, u), dot(eu, u));
    float y = clamp(t * dot(dir, ev) - dot(c, ev), -dot(ev, v), dot(ev, v));
    return safeNormalize(c + x * eu + y * ev);
}

// 2 atan(y, x) / y for y >= 0: 2 (1 - t^2 / 3 + t^4 / 5) / x with t = y / x where y < x / 32
// (relative error t^6 / 7 < 1e-9), as y may round to 0 there; max: y = 0 with x <= 0 is 0 / 0
float rectAtanRatio(float y, float x)
{
    if (y < 0.03125 * x)
    {
        float t = y / x;
        float t2 = t * t;
        return 2.0 * (1.0 - t2 * (1.0 / 3.0 - 0.2 * t2)) / x;
    }
    return 2.0 * atan(y, x) / max(y, MIN_DIVISOR); // max: y = 0 with x <= 0 is 0 / 0
}

// The rectangle's solid angle seen from P over its area (two triangles, Van Oosterom and
// Strackee 1983: tan(omega / 2) = a.(b x c) / (1 + a.b + a.c + b.c) for unit corners, where
// a.(b x c) = area h / (|a| |b| |c|) at height h): no division by an area that may round to 0;
// 0 behind the emitting side; a point-sized rectangle's is cos(theta_e) / d^2. max: a corner
// at P has no direction (MIN_EMITTER_DISTANCE; no 1 cm floor: the height h <= |p0| keeps
// h / |p0| <= 1, so the ratio is finite at any distance)
float rectSolidAngleRatio(vec3 P, vec3 position, vec3 u, vec3 v)
{
    vec3 c = position - P;
    vec3 m = rectNormal(u, v);
    float area = rectArea(u, v);
    vec3 p0 = c - u - v;
    vec3 p1 = c + u - v;
    vec3 p2 = c + u + v;
    vec3 p3 = c - u + v;
    vec3 a0 = safeNormalize(p0);
    vec3 a1 = safeNormalize(p1);
    vec3 a2 = safeNormalize(p2);
    vec3 a3 = safeNormalize(p3);
    // 1 / |p| as 1 / (unit(p).p): p.p overflows fp16 past 256; max: a corner at P has no
    // direction (MIN_EMITTER_DISTANCE floors the distance, as large as 1 / |p|^2 allows)
    float k = max(-dot(c, m), 0.0) / max(dot(a0, p0), MIN_EMITTER_DISTANCE)
        / max(dot(a2, p2), MIN_EMITTER_DISTANCE);
    float i1 = 1.0 / max(dot(a1, p1), MIN_EMITTER_DISTANCE);
    float i3 = 1.0 / max(dot(a3, p3), MIN_EMITTER_DISTANCE);
    float x1 = 1.0 + dot(a0, a1) + dot(a0, a2) + dot(a1, a2);
    float x3 = 1.0 + dot(a0, a2) + dot(a0, a3) + dot(a2, a3);
    return rectIsPoint(c, u, v) ? rectPointRatio(c, m) : k * (i1 * rectAtanRatio(area * k * i1, x1) + i3 * rectAtanRatio(area * k * i3, x3));
}
