#version 450 core
// Hand-written, scene 4: Lambert + Blinn-Phong (no normalisation) under 8 positional lights.

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform vec3 uKd;
uniform vec3 uKs;
uniform float uBlinnPhongNs;
uniform vec3 uPositionalPosition[8]; // camera space
uniform vec3 uPositionalColor[8];

layout(location = 0) out vec4 fragColor;

void main()
{
    // max: normalize(0) is NaN; inversesqrt of the floored squared length instead
    vec3 N = vNormal * inversesqrt(max(dot(vNormal, vNormal), 1.0e-12));
    vec3 V = -(vPosition * inversesqrt(max(dot(vPosition, vPosition), 1.0e-12)));
    // max: pow(0, 0) is undefined
    float ns = max(uBlinnPhongNs, 1.0e-4);
    vec3 color = vec3(0.0);
    for (int i = 0; i < 8; ++i)
    {
        vec3 toLight = uPositionalPosition[i] - vPosition;
        float d2 = dot(toLight, toLight);
        vec3 L = toLight * inversesqrt(max(d2, 1.0e-12));
        vec3 H = L + V;
        H *= inversesqrt(max(dot(H, H), 1.0e-12));
        float NL = dot(N, L);
        float D = clamp(NL, 0.0, 1.0);
        float S = step(0.0, NL) * pow(clamp(dot(N, H), 0.0, 1.0), ns);
        // max: 1/d^2 stays finite at d = 0
        color += uPositionalColor[i] / max(d2, 1.0e-4) * (uKd * D + uKs * S);
    }
    fragColor = vec4(color, 1.0);
}
