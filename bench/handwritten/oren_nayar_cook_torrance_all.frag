#version 450 core
// Hand-written, scene 3: Oren-Nayar (trig-free) + Cook-Torrance (GGX in Filament's form,
// height-correlated Smith, Schlick) under one ambient, directional, positional and spot light.

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform vec3 uKa;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uOrenNayarSigma2;
uniform float uCookTorranceRoughness;
uniform float uCookTorranceF0;
uniform vec3 uAmbientColor;
uniform vec3 uDirectionalDirection; // unit, camera space
uniform vec3 uDirectionalColor;
uniform vec3 uPositionalPosition; // camera space
uniform vec3 uPositionalColor;
uniform vec3 uSpotPosition; // camera space
uniform vec3 uSpotDirection; // unit, camera space
uniform vec2 uSpotCone; // (scale, offset) of the smoothstep, from the CPU
uniform vec3 uSpotColor;

layout(location = 0) out vec4 fragColor;

vec3 N;
vec3 V;
float NV; // Oren-Nayar's clamp(N.V, 0, 1)
vec3 Vd; // the view Oren-Nayar sees: V, or below the horizon the grazing view in its azimuth
float NoV; // Cook-Torrance's floored N.V
float onA;
float onB;
float alpha;
float a2;

vec3 brdf(vec3 L, vec3 radiance)
{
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
    float ggx = k * k * 0.31830989;
    float vis = 0.5 / (NL * sqrt((NoV - a2 * NoV) * NoV + a2) + NoV * sqrt((NL - a2 * NL) * NL + a2));
    float x = 1.0 - VoH;
    float x2 = x * x;
    float F = uCookTorranceF0 + (1.0 - uCookTorranceF0) * (x2 * x2 * x);
    float S = 3.14159265 * ggx * vis * F * NL;
    return radiance * (uKd * D + uKs * S);
}

void main()
{
    // max: normalize(0) is NaN; inversesqrt of the floored squared length instead
    N = vNormal * inversesqrt(max(dot(vNormal, vNormal), 1.0e-12));
    V = -(vPosition * inversesqrt(max(dot(vPosition, vPosition), 1.0e-12)));
    float dotNV = dot(N, V);
    NV = clamp(dotNV, 0.0, 1.0);
    // max: V along -N has no azimuth (0, no V')
    vec3 tangent = V - N * dotNV;
    Vd = dotNV < 0.0 ? tangent * inversesqrt(max(dot(tangent, tangent), 1.0e-12)) : V;
    // max: Smith's visibility divides by N.V at a grazing view
    NoV = max(dotNV, 1.0e-4);
    float sigma2 = uOrenNayarSigma2;
    onA = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
    onB = 0.45 * sigma2 / (sigma2 + 0.09);
    // max: alpha = 0 makes GGX 0/0 (Filament's floor)
    alpha = max(uCookTorranceRoughness * uCookTorranceRoughness, 0.002025);
    a2 = alpha * alpha;

    vec3 color = uKa * uAmbientColor;
    color += brdf(uDirectionalDirection, uDirectionalColor);

    vec3 toLight = uPositionalPosition - vPosition;
    float d2 = dot(toLight, toLight);
    // max: a light at the fragment gives L = 0; 1/d^2 stays finite at d = 0
    color += brdf(toLight * inversesqrt(max(d2, 1.0e-12)), uPositionalColor / max(d2, 1.0e-4));

    toLight = uSpotPosition - vPosition;
    d2 = dot(toLight, toLight);
    vec3 L = toLight * inversesqrt(max(d2, 1.0e-12));
    float t = clamp(dot(-L, uSpotDirection) * uSpotCone.x + uSpotCone.y, 0.0, 1.0);
    color += brdf(L, uSpotColor * (t * t * (3.0 - 2.0 * t) / max(d2, 1.0e-4)));

    fragColor = vec4(color, 1.0);
}
