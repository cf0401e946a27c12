// Blinn-Phong specular: S = norm(ns) (N.H)^ns, H halfway between L and V (course 4.3);
// blinnPhongLobe is the normalization option's norm(ns) x^ns.
float blinnPhong(vec3 N, vec3 L, vec3 H, float ns)
{
    // N.L > 0: no highlight from a light behind or at the horizon, nor for a zero normal;
    // clamp: pow(0, 0) is undefined, and fp16 holds no exponent past MAX_EXPONENT
    return float(dot(N, L) > 0.0)
        * blinnPhongLobe(saturate(dot(N, H)), clamp(ns, MIN_EXPONENT, MAX_EXPONENT));
}
