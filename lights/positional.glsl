// Positional (omni) light (w = 1): L = LP.xyz - P, radiance falls with 1/d^2 (course 4.2).
// highp form: fp32 squares any distance up to 1e19 (positional_mediump.glsl is the fp16 form).
IncidentLight positionalLight(vec3 P, vec3 lightPosition, vec3 color)
{
    vec3 toLight = lightPosition - P;
    float d2 = dot(toLight, toLight);
    IncidentLight light;
    // max: a light at the fragment gives L = 0 (unlit), not normalize(0)
    light.L = toLight * inversesqrt(max(d2, MIN_MAGNITUDE * MIN_MAGNITUDE));
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor)
    light.radiance = color / max(d2, MIN_DISTANCE * MIN_DISTANCE);
    return light;
}
