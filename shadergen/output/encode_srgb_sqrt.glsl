// sRGB approximated by square roots (Ian Taylor, 2012): three sqrt instead of a pow,
// a S1 + b S2 - c S3 with S1 = sqrt(x), S2 = sqrt(S1), S3 = sqrt(S2); x in [0, 1].
vec3 encodeSrgbSqrt(vec3 x)
{
    vec3 s1 = sqrt(max(x, 0.0));
    vec3 s2 = sqrt(s1);
    vec3 s3 = sqrt(s2);
    return clamp(0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, 0.0, 1.0);
}
