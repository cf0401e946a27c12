// Positional (omni) light (w = 1): L = LP.xyz - P, radiance falls with 1/d^2 (course 4.2).
// highp form: fp32 squares any distance up to 1e19 (positional_mediump.glsl is the fp16 form).
vec3 positionalL(vec3 P, vec3 lightPosition, vec3 color)
{
    vec3 toLight = lightPosition - P;
    // max: a light at the fragment gives L = 0 (unlit), not normalize(0)
    return toLight * inversesqrt(max(dot(toLight, toLight), MIN_MAGNITUDE * MIN_MAGNITUDE));
}

vec3 positionalRadiance(vec3 L, vec3 P, vec3 lightPosition, vec3 color)
{
    vec3 toLight = lightPosition - P;
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor)
    return color / max(dot(toLight, toLight), MIN_DISTANCE * MIN_DISTANCE);
}
