// Positional (omni) light (w = 1): L = LP.xyz - P, radiance falls with 1/d^2 (course 4.2).
IncidentLight positionalLight(vec3 P, vec3 lightPosition, vec3 color)
{
    vec3 toLight = lightPosition - P;
    float d2 = dot(toLight, toLight);
    IncidentLight light;
    // max: a light at the fragment gives L = 0 (unlit), not normalize(0)
    light.L = toLight * inversesqrt(max(d2, MIN_LENGTH2));
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor)
    light.radiance = color / max(d2, MIN_DISTANCE2);
    return light;
}
