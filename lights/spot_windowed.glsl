// Spot light with a range: spotRadiance times a window that ends the light at
// d = range (UE4, Filament)
vec3 spotWindowedRadiance(vec3 P, vec3 L, vec3 position, vec3 direction, float scale,
        float offset, vec3 color, float range)
{
    return spotRadiance(P, L, position, direction, scale, offset, color)
        * rangeWindow(position - P, range);
}
