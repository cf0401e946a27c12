// Directional light (w = 0): L = LP.xyz, constant radiance (course 4.2).
vec3 directionalL(vec3 direction, vec3 color)
{
    return direction;
}

vec3 directionalRadiance(vec3 L, vec3 direction, vec3 color)
{
    return color;
}
