// ACES filmic, Stephen Hill's fit (BakingLab): sRGB -> AP1-ish input matrix, the RRT + ODT
// rational fit, the output matrix back to sRGB, saturate.
vec3 toneMapAcesHill(vec3 x)
{
    // the matrices' columns (GLSL fills a mat3 column by column)
    const mat3 inputMatrix = mat3(0.59719, 0.07600, 0.02840,
                                  0.35458, 0.90834, 0.13383,
                                  0.04823, 0.01566, 0.83777);
    const mat3 outputMatrix = mat3(1.60475, -0.10208, -0.00327,
                                   -0.53108, 1.10813, -0.07276,
                                   -0.07367, -0.00605, 1.07602);
    // (v(v + a) - b) / (v(cv + d) + e), both divided by v: no v^2 to overflow fp16 past
    // v = 256; v >= MIN_DIVISOR keeps b / v and e / v finite (the ratio is f(0) there)
    vec3 v = max(inputMatrix * max(x, 0.0), MIN_DIVISOR);
    vec3 fit = (v + 0.0245786 - 0.000090537 / v) / (0.983729 * v + 0.4329510 + 0.238081 / v);
    return clamp(outputMatrix * fit, 0.0, 1.0);
}
