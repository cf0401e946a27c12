#version 450 core
// Hand-written, scene 1: Lambert under one directional light.

layout(location = 0) in vec3 vNormal;

uniform vec3 uKd;
uniform vec3 uDirectionalDirection; // unit, camera space (normalised on the CPU)
uniform vec3 uDirectionalColor;

layout(location = 0) out vec4 fragColor;

void main()
{
    // max: normalize(0) is NaN; a zero normal shades black instead
    vec3 N = vNormal * inversesqrt(max(dot(vNormal, vNormal), 1.0e-12));
    float D = clamp(dot(N, uDirectionalDirection), 0.0, 1.0);
    fragColor = vec4(uDirectionalColor * (uKd * D), 1.0);
}
