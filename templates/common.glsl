// Unit vector, or 0 for a zero vector: normalize(0) is undefined (Unity SRP's SafeNormalize).
vec3 safeNormalize(vec3 v)
{
    // max: inversesqrt(0) is +inf and 0 * inf is NaN
    return v * inversesqrt(max(dot(v, v), MIN_LENGTH2));
}
