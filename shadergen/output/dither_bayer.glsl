// Ordered dithering before the 8-bit write (Bayer 1973): an offset of -1/2 to +1/2 of one
// level, from the pixel's place in an 8 x 8 Bayer matrix, so that the levels an 8-bit
// target rounds to average to the value over each tile, and a gradient that changes by
// less than a level across many pixels shows no steps. The matrix, normalised to [0, 1):
// each 2 x 2 level adds a quarter of the one below (ditherBayer2: 0, 2, 3, 1 quarters); floor and
// fract only, so that ES 1.00 (no integer operations) writes it too.
float ditherBayer2(vec2 a)
{
    // the pixel's column and row odd (1) or even (0): exact at any size
    vec2 odd = mod(floor(a), 2.0);
    return fract(0.5 * odd.x + 0.75 * odd.y);
}

vec3 ditherBayer(vec3 x)
{
    vec2 p = gl_FragCoord.xy;
    float b = ditherBayer2(p) + 0.25 * (ditherBayer2(0.5 * p) + 0.25 * ditherBayer2(0.25 * p));
    // (b + 1/128 - 1/2) / 255: symmetric about 0, 0 and 1 stay 0 and 1 once rounded
    return x + (b - 63.0 / 128.0) * (1.0 / 255.0);
}
