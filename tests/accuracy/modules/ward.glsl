// Ward's anisotropic lobe, unnormalised: S = N.L exp(-((H.T/ax)^2 + (H.B/ay)^2) / (N.H)^2),
// B = cross(N, T): the highlight is ax wide along the tangent and ay across it.
float ward(vec3 N, vec3 T, vec3 L, vec3 H, float alphaX, float alphaY)
{
    float nl = dot(N, L);
    float nh = dot(N, H);
    // below N.H = 1/64 the exponent is past 4000 (alpha <= 1): exp gives 0 in any float;
    // and nh * nh stays a normal fp16 number (0 / 0 was NaN)
    if (nl <= 0.0 || nh < 0.015625)
        return 0.0;
    vec3 B = cross(N, T);
    float x = dot(H, T) / alphaX;
    float y = dot(H, B) / alphaY;
    return nl * exp(-(x * x + y * y) / (nh * nh));
}
