// sRGB encoding, exact (IEC 61966-2-1): 12.92 x up to 0.0031308, 1.055 x^(1/2.4) - 0.055
// above; x in [0, 1].
vec3 encodeSrgb(vec3 x)
{
    // max: pow's argument stays above 0 (pow(0, y) is exact, but the branch not taken
    // need not be evaluated with care)
    vec3 high = 1.055 * pow(max(x, 0.0031308), vec3(1.0 / 2.4)) - 0.055;
    return mix(high, 12.92 * x, step(x, vec3(0.0031308)));
}
