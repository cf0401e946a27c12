// AgX, as three.js r160 writes it (after Filament and Blender): rec. 2020 primaries, an
// inset matrix, log2 from -12.47 to +4.03 EV about 0.18, a sixth-degree sigmoid, the
// outset matrix, 2.2 back to linear, rec. 709 again, clamped.
vec3 agxContrast(vec3 x)
{
    vec3 x2 = x * x;
    vec3 x4 = x2 * x2;
    return 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2
        + 0.1191 * x - 0.00232;
}

vec3 toneMapAgx(vec3 color)
{
    const mat3 srgbToRec2020 = mat3(0.6274, 0.0691, 0.0164,
                                    0.3293, 0.9195, 0.0880,
                                    0.0433, 0.0113, 0.8956);
    const mat3 rec2020ToSrgb = mat3(1.6605, -0.1246, -0.0182,
                                    -0.5876, 1.1329, -0.1006,
                                    -0.0728, -0.0083, 1.1187);
    const mat3 inset = mat3(0.856627153315983, 0.137318972929847, 0.11189821299995,
                            0.0951212405381588, 0.761241990602591, 0.0767994186031903,
                            0.0482516061458583, 0.101439036467562, 0.811302368396859);
    const mat3 outset = mat3(1.1271005818144368, -0.1413297634984383, -0.14132976349843826,
                             -0.11060664309660323, 1.157823702216272, -0.11060664309660294,
                             -0.016493938717834573, -0.016493938717834257, 1.2519364065950405);
    const float minEv = -12.47393; // log2(2^-10 * 0.18)
    const float maxEv = 4.026069;  // log2(2^6.5 * 0.18)
    color = inset * (srgbToRec2020 * color);
    // 1e-4: below 2^-12.47 = 1.8e-4 every value maps to 0 alike (three.js writes 1e-10,
    // which fp16 flushes to 0, and log2(0) is -inf)
    color = clamp((log2(max(color, 1.0e-4)) - minEv) / (maxEv - minEv), 0.0, 1.0);
    color = outset * agxContrast(color);
    color = pow(max(color, 0.0), vec3(2.2));
    return clamp(rec2020ToSrgb * color, 0.0, 1.0);
}
