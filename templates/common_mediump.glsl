// Unit vector, or 0 for a zero vector: normalize(0) is undefined (Unity SRP's SafeNormalize).
// mediump form: fp16 cannot square a vector longer than 256 (common.glsl is the highp form).
vec3 safeNormalize(vec3 v)
{
    vec3 a = abs(v);
    // divide by the largest component first: dot(v, v) overflows fp16 (mediump) past
    // |v| = 256 and underflows below |v| = 2^-7; dot(u, u) is then in [1, 3]
    // max: a vector whose largest component is below MIN_MAGNITUDE has no direction;
    // it shrinks to 0 with v instead of dividing 0 by 0
    vec3 u = v / max(max(max(a.x, a.y), a.z), MIN_MAGNITUDE);
    // max: inversesqrt(0) is +inf and 0 * inf is NaN; dot(u, u) >= 1 wherever v has a direction
    return u * inversesqrt(max(dot(u, u), 1.0));
}
