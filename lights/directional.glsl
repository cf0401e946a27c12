// Directional light (w = 0): L = LP.xyz, constant radiance (course 4.2).
IncidentLight directionalLight(vec3 direction, vec3 color)
{
    IncidentLight light;
    light.L = direction;
    light.radiance = color;
    return light;
}
