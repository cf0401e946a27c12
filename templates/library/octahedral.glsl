// A unit vector from a point of the square [-1, 1]^2: the octahedral map (Cigolle et
// al. 2014) undone. The map projects the vector onto |x| + |y| + |z| = 1 and folds the
// lower half over the diagonals, so two numbers hold a normal to their precision.
vec2 octSign(vec2 p) { return vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0); }

vec3 octDecode(vec2 p)
{
    vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
    n.xy -= octSign(n.xy) * max(-n.z, 0.0);
    // normalize: n lies on the octahedron, so |n| >= 1/sqrt(3) and never 0
    return normalize(n);
}
