// The rectangle's area, 4 |u| |v| (the half-axes are perpendicular), as products of lengths:
// cross(u, v) squares them, and fp16 holds no square below 6e-5
float rectArea(vec3 u, vec3 v) { return 4.0 * dot(safeNormalize(u), u) * dot(safeNormalize(v), v); }

// Whether the rectangle is small enough to be a point: its half-axes' sum below
// POINT_EMITTER_SIZE times its distance, where treating it as a point is off by less than
// its edge sum's rounding (the four edge terms ~ size / d cancel to a sum ~ (size / d)^2)
bool rectIsPoint(vec3 c, vec3 u, vec3 v) { return dot(safeNormalize(u), u) + dot(safeNormalize(v), v) < POINT_EMITTER_SIZE * dot(safeNormalize(c), c); }

// The solid angle over the area of a rectangle seen as a point c from P: cos(theta_e) / d^2,
// 0 behind its emitting side. 1 / d^2 as (1 / d)^2: d^2 overflows fp16 past 256; max: a
// light at P (MIN_EMITTER_DISTANCE: a point's d is at least POINT_EMITTER_SIZE / size there)
float rectPointRatio(vec3 c, vec3 m)
{
    vec3 l = safeNormalize(c);
    float inv = 1.0 / max(dot(l, c), MIN_EMITTER_DISTANCE);
    return max(-dot(l, m), 0.0) * inv * inv;
}
