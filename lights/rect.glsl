// Rectangle light: centre `position`, perpendicular half-axes u and v; it emits colour / area
// (area = 4 |u x v|) towards the side u x v points to and nothing behind it, so that far away
// and face on it brings colour / d^2, as a point light at its centre.
// The unit normal of the emitting side, from the unit half-axes (perpendicular, so their
// cross product is unit length): cross(u, v) squares their lengths, which fp16 cannot below 8e-3
vec3 rectNormal(vec3 u, vec3 v) { return cross(safeNormalize(u), safeNormalize(v)); }
