#version 450 core
// Hand-written, scene 6: Oren-Nayar (trig-free) + Cook-Torrance (GGX in Filament's form,
// height-correlated Smith, Schlick) under 8 positional lights.

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform vec3 uKd;
uniform vec3 uKs;
uniform float uOrenNayarSigma2;
uniform float uCookTorranceRoughness;
uniform float uCookTorranceF0;
uniform vec3 uPositionalPosition[8]; // camera space
uniform vec3 uPositionalColor[8];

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
    // max: Smith's visibility divides by N.V at a grazing view
    float NoV = max(dotNV, 1.0e-4);
    float sigma2 = uOrenNayarSigma2;
    float onA = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    float onB = 0.45 * sigma2 / (sigma2 + 0.09);
    // max: alpha = 0 makes GGX 0/0 (Filament's floor)
    float alpha = max(uCookTorranceRoughness * uCookTorranceRoughness, 0.002025);
    float a2 = alpha * alpha;
    float smithV = sqrt((NoV - a2 * NoV) * NoV + a2);

    vec3 color = vec3(0.0);
    for (int i = 0; i < 8; ++i)
    {
        vec3 toLight = uPositionalPosition[i] - vPosition;
        float d2 = dot(toLight, toLight);
        // max: a light at the fragment gives L = 0
        vec3 L = toLight * inversesqrt(max(d2, 1.0e-12));
        // max: normalize(0) is NaN when V = -L
        vec3 H = L + V;
        H *= inversesqrt(max(dot(H, H), 1.0e-12));
        float NL = clamp(dot(N, L), 0.0, 1.0);
        // Oren-Nayar, trig-free; max: the ratio is 0/0 at N.L = N.V = 0
        float s = max(0.0, dot(L, Vd) - NL * NV);
        float D = onA * NL + onB * s * (NL / max(max(NL, NV), 1.0e-12));
        // GGX (|N x H|^2 for 1 - NoH^2), Smith height-correlated, Schlick
        float NoH = clamp(dot(N, H), 0.0, 1.0);
        float VoH = clamp(dot(V, H), 0.0, 1.0);
        vec3 NxH = cross(N, H);
        float k = alpha / (dot(NxH, NxH) + (NoH * alpha) * (NoH * alpha));
        float vis = 0.5 / (NL * smithV + NoV * sqrt((NL - a2 * NL) * NL + a2));
        float x = 1.0 - VoH;
        float x2 = x * x;
        float F = uCookTorranceF0 + (1.0 - uCookTorranceF0) * (x2 * x2 * x);
        float S = 3.14159265 * (k * k * 0.31830989) * vis * F * NL;
        // max: 1/d^2 stays finite at d = 0
        color += uPositionalColor[i] / max(d2, 1.0e-4) * (uKd * D + uKs * S);
    }
    fragColor = vec4(color, 1.0);
}
