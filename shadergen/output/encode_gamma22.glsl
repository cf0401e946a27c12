// sRGB approximated by a pure power: x^(1/2.2), x in [0, 1] (too bright below 0.02).
vec3 encodeGamma22(vec3 x)
{
    return pow(max(x, 0.0), vec3(1.0 / 2.2));
}
