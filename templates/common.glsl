// Unit vector, or 0 for a zero vector: normalize(0) is undefined (Unity SRP's SafeNormalize).
// highp form: fp32 squares any length up to 1e19 (common_mediump.glsl is the fp16 form).
vec3 safeNormalize(vec3 v)
{
    // max: inversesqrt(0) is +inf and 0 * inf is NaN; a vector shorter than
    // MIN_MAGNITUDE has no direction and shrinks to 0 with v
    return v * inversesqrt(max(dot(v, v), MIN_MAGNITUDE * MIN_MAGNITUDE));
}
