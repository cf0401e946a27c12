#version 450 core
// Hand-written, scene 7: Oren-Nayar (trig-free) alone under 4 directional lights.

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform vec3 uKd;
uniform float uOrenNayarSigma2;
uniform vec3 uDirectionalDirection[4]; // unit, camera space
uniform vec3 uDirectionalColor[4];

layout(location = 0) out vec4 fragColor;

void main()
{
    // max: normalize(0) is NaN; inversesqrt of the floored squared length instead
    vec3 N = vNormal * inversesqrt(max(dot(vNormal, vNormal), 1.0e-12));
    vec3 V = -(vPosition * inversesqrt(max(dot(vPosition, vPosition), 1.0e-12)));
    float dotNV = dot(N, V);
    float NV = clamp(dotNV, 0.0, 1.0);
    // below the horizon Oren-Nayar sees the grazing view in V's azimuth; max: V along -N has
    // no azimuth (0, no V')
    vec3 tangent = V - N * dotNV;
    vec3 Vd = dotNV < 0.0 ? tangent * inversesqrt(max(dot(tangent, tangent), 1.0e-12)) : V;
    float sigma2 = uOrenNayarSigma2;
    float onA = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    float onB = 0.45 * sigma2 / (sigma2 + 0.09);

    vec3 color = vec3(0.0);
    for (int i = 0; i < 4; ++i)
    {
        vec3 L = uDirectionalDirection[i];
        float NL = clamp(dot(N, L), 0.0, 1.0);
        // Oren-Nayar, trig-free; max: the ratio is 0/0 at N.L = N.V = 0
        float s = max(0.0, dot(L, Vd) - NL * NV);
        float D = onA * NL + onB * s * (NL / max(max(NL, NV), 1.0e-12));
        color += uDirectionalColor[i] * (uKd * D);
    }
    fragColor = vec4(color, 1.0);
}
