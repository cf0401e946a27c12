// Rectangle light, diffuse incidence: the vector irradiance F of the rectangle clipped by the
// horizon (Lambert's edge sum, the cosine case of Heitz et al. 2016), over colour / area. N.F is
// the irradiance, F / |F| the light's mean direction. Vertices are c + e: c the centre from P,
// e an offset in the rectangle's plane.

// The edge from p = c + a to q = c + b: unit(p x q) times the angle between them, as
// (p x q) atan(s, p.q) / s with s = |p x q|; p x q as c x (b - a) + a x b, which does not
// cancel as the edge shrinks; max: s = 0 is 0 / 0
vec3 rectEdge(vec3 c, vec3 a, vec3 b)
{
    vec3 n = cross(c, b - a) + cross(a, b);
    float s = length(n);
    return n * (atan(s, dot(c + a, c + b)) / max(s, MIN_DIVISOR));
}

// The part of the edge c + a -> c + b above the horizon (N.X >= 0), and where the polygon
// leaves the horizon and enters it again: a vertex below it moves to the crossing x (both
// below: p = q = x, an edge of length 0). Where N.p and N.q have opposite signs,
// N.p / (N.p - N.q) = |N.p| / (|N.p| + |N.q|); max: both 0 is 0 / 0. No branch, so that a
// compiler sees the same arithmetic in rectHorizonL and rectHorizonRadiance and does it once
vec3 rectClippedEdge(vec3 c, vec3 a, vec3 b, vec3 N, inout vec3 leave, inout vec3 enter)
{
    float ga = dot(N, c + a);
    float gb = dot(N, c + b);
    vec3 x = a + (b - a) * (abs(ga) / max(abs(ga) + abs(gb), MIN_DIVISOR));
    enter = ga < 0.0 && gb >= 0.0 ? x : enter;
    leave = ga >= 0.0 && gb < 0.0 ? x : leave;
    return rectEdge(c, ga >= 0.0 ? a : x, gb >= 0.0 ? b : x);
}

// F over colour / area at P: the four edges clipped by the horizon, then the polygon's edge
// along the horizon from where it leaves to where it enters (0 when nothing is clipped:
// leave = enter = 0); 0 behind the emitting side. Angles do not change with scale: c, u and v
// are divided by |c| + |u| + |v| first (|x| as unit(x).x: x.x overflows fp16 past 256; max:
// all three 0 is 0 / 0)
vec3 rectVectorIrradiance(vec3 P, vec3 N, vec3 position, vec3 u, vec3 v)
{
    vec3 c = position - P;
    float k = 1.0 / max(dot(safeNormalize(c), c) + dot(safeNormalize(u), u) + dot(safeNormalize(v), v), MIN_DIVISOR);
    c *= k;
    u *= k;
    v *= k;
    vec3 leave = vec3(0.0);
    vec3 enter = vec3(0.0);
    vec3 F = rectClippedEdge(c, -u - v, u - v, N, leave, enter);
    F += rectClippedEdge(c, u - v, u + v, N, leave, enter);
    F += rectClippedEdge(c, u + v, v - u, N, leave, enter);
    F += rectClippedEdge(c, v - u, -u - v, N, leave, enter);
    F += rectEdge(c, leave, enter);
    // the corners run counter-clockwise seen from the front, clockwise seen from P: -1/2
    return F * (-0.5 * float(dot(c, cross(u, v)) < 0.0));
}

// F's direction; a rectangle small enough to be a point lights along the way to its centre
vec3 rectHorizonL(vec3 P, vec3 N, vec3 position, vec3 u, vec3 v)
{
    vec3 c = position - P;
    return safeNormalize(rectIsPoint(c, u, v) ? c : rectVectorIrradiance(P, N, position, u, v));
}

// colour / area x |F|, so that radiance x N.L is the irradiance (the same arithmetic as
// rectHorizonL's, which compilers do once); a point-sized rectangle's |F| / area is its
// solid angle over its area. max: a small rectangle's area may round to 0 in fp16; min:
// radiance * 0 stays 0 (inf * 0 is NaN)
vec3 rectHorizonRadiance(vec3 P, vec3 N, vec3 position, vec3 u, vec3 v, vec3 color)
{
    vec3 c = position - P;
    float ratio = rectIsPoint(c, u, v) ? rectPointRatio(c, rectNormal(u, v)) : length(rectVectorIrradiance(P, N, position, u, v)) / max(rectArea(u, v), MIN_DIVISOR);
    return min(color * ratio, MAX_VALUE);
}
