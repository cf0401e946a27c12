// ACES filmic, Narkowicz 2015's fit of the RRT + ODT: saturate(x(ax + b) / (x(cx + d) + e)).
vec3 toneMapAces(vec3 x)
{
    // the curve is 1 from x = 7.24 on; 64: its squares stay inside fp16 (2.51 * 64^2)
    x = clamp(x, 0.0, 64.0);
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
