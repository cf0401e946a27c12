// Ambient light: a constant colour, added once and multiplied by Ka (course 4.2).
vec3 ambientLight(vec3 color)
{
    return color;
}
