// A unit vector as a point of the square [-1, 1]^2 (the octahedral map; octDecode
// undoes it)
vec2 octSign(vec2 p) { return vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0); }

vec2 octEncode(vec3 n)
{
    // max: a zero vector (no normal) maps to the centre instead of dividing 0 by 0
    vec2 p = n.xy / max(abs(n.x) + abs(n.y) + abs(n.z), MIN_MAGNITUDE);
    return n.z >= 0.0 ? p : (1.0 - abs(p.yx)) * octSign(p);
}
