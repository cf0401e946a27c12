// Spot light: a positional light in a cone around `direction` (course 4.2).
// cone = (scale, offset) from the CPU, so that t = smoothstep(cos(angle_max),
// cos(angle_min), dot(-L, direction)) stays defined when the two angles are equal.
// highp form: fp32 squares any distance up to 1e19 (spot_mediump.glsl is the fp16 form).
vec3 spotL(vec3 P, vec3 lightPosition, vec3 direction, vec2 cone, vec3 color)
{
    vec3 toLight = lightPosition - P;
    // max: a light at the fragment gives L = 0 (unlit), not normalize(0)
    return toLight * inversesqrt(max(dot(toLight, toLight), MIN_MAGNITUDE * MIN_MAGNITUDE));
}

vec3 spotRadiance(vec3 L, vec3 P, vec3 lightPosition, vec3 direction, vec2 cone, vec3 color)
{
    vec3 toLight = lightPosition - P;
    float d2 = dot(toLight, toLight);
    float t = clamp(dot(-L, direction) * cone.x + cone.y, 0.0, 1.0);
    // max: 1/d^2 stays finite at d = 0 (Filament's 1 cm floor)
    return color * (t * t * (3.0 - 2.0 * t) / max(d2, MIN_DISTANCE * MIN_DISTANCE));
}
