// Positional light with a range: colour / d^2 (positionalRadiance) times a window that
// ends the light at d = range (UE4, Filament)
vec3 positionalWindowedRadiance(vec3 P, vec3 position, vec3 color, float range)
{
    return positionalRadiance(P, position, color) * rangeWindow(position - P, range);
}
