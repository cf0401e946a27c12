#version 450 core
// Hand-written, scene 2: Lambert + Blinn-Phong (no normalisation) under one positional light.

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform vec3 uKd;
uniform vec3 uKs;
uniform float uBlinnPhongNs;
uniform vec3 uPositionalPosition; // camera space
uniform vec3 uPositionalColor;

layout(location = 0) out vec4 fragColor;

void main()
{
    // max: normalize(0) is NaN; inversesqrt of the floored squared length instead
    vec3 N = vNormal * inversesqrt(max(dot(vNormal, vNormal), 1.0e-12));
    vec3 V = -(vPosition * inversesqrt(max(dot(vPosition, vPosition), 1.0e-12)));
    vec3 toLight = uPositionalPosition - vPosition;
    float d2 = dot(toLight, toLight);
    vec3 L = toLight * inversesqrt(max(d2, 1.0e-12));
    vec3 H = L + V;
    H *= inversesqrt(max(dot(H, H), 1.0e-12));
    float NL = dot(N, L);
    float D = clamp(NL, 0.0, 1.0);
    // step: no highlight from behind; max: pow(0, 0) is undefined
    float S = step(0.0, NL) * pow(clamp(dot(N, H), 0.0, 1.0), max(uBlinnPhongNs, 1.0e-4));
    // max: 1/d^2 stays finite at d = 0
    vec3 radiance = uPositionalColor / max(d2, 1.0e-4);
    fragColor = vec4(radiance * (uKd * D + uKs * S), 1.0);
}
