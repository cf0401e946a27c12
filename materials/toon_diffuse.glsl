// Toon diffuse: D quantized into bands (course 4.3's 0.4 step(0.5, D) + 0.2 step(0.7, D)).
float toonDiffuse(float D, float step1, float level1, float step2, float level2)
{
    return level1 * step(step1, D) + level2 * step(step2, D);
}
