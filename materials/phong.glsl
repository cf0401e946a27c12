// Phong specular: S = (R.L)^ns, R = reflect(-V, N) the view vector mirrored about N, which
// unlike the mirrored light vector does not depend on the light (course 4.3).
float phong(vec3 N, vec3 L, vec3 V, float ns)
{
    // N.L > 0: no highlight from a light behind or at the horizon, nor for a zero normal;
    // clamp: pow(0, 0) is undefined, and fp16 holds no exponent past MAX_EXPONENT
    return float(dot(N, L) > 0.0)
        * pow(saturate(dot(reflect(-V, N), L)), clamp(ns, MIN_EXPONENT, MAX_EXPONENT));
}
