#version 450 core
// Über-shader: every light kind and every BRDF in one program, chosen by uniforms at
// run time, with loops over up to MAX_LIGHTS lights of each kind. What one writes
// without a generator. Formulas and guards as the generated default variants
// (Oren-Nayar trig-free, Blinn-Phong without normalisation, Cook-Torrance with
// Filament's GGX and Schlick's Fresnel), so the images agree.

#define MAX_LIGHTS 8

#define DIFFUSE_NONE 0
#define DIFFUSE_LAMBERT 1
#define DIFFUSE_MINNAERT 2
#define DIFFUSE_OREN_NAYAR 3

#define SPECULAR_NONE 0
#define SPECULAR_PHONG 1
#define SPECULAR_BLINN_PHONG 2
#define SPECULAR_COOK_TORRANCE 3

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform int uDiffuseModel;
uniform int uSpecularModel;
uniform bool uToon;

uniform vec3 uKa;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uMinnaertM;
uniform float uOrenNayarSigma2;
uniform float uPhongNs;
uniform float uBlinnPhongNs;
uniform float uCookTorranceRoughness;
uniform float uCookTorranceF0;
uniform float uToonDiffuseStep1;
uniform float uToonDiffuseLevel1;
uniform float uToonDiffuseStep2;
uniform float uToonDiffuseLevel2;
uniform float uToonSpecularStep;

uniform int uAmbientCount;
uniform int uDirectionalCount;
uniform int uPositionalCount;
uniform int uSpotCount;
uniform vec3 uAmbientColor[MAX_LIGHTS];
uniform vec3 uDirectionalDirection[MAX_LIGHTS]; // unit, camera space
uniform vec3 uDirectionalColor[MAX_LIGHTS];
uniform vec3 uPositionalPosition[MAX_LIGHTS]; // camera space
uniform vec3 uPositionalColor[MAX_LIGHTS];
uniform vec3 uSpotPosition[MAX_LIGHTS]; // camera space
uniform vec3 uSpotDirection[MAX_LIGHTS]; // unit, camera space
uniform vec2 uSpotCone[MAX_LIGHTS]; // (scale, offset) of the smoothstep, from the CPU
uniform vec3 uSpotColor[MAX_LIGHTS];

layout(location = 0) out vec4 fragColor;

vec3 safeNormalize(vec3 v)
{
    // max: normalize(0) is NaN
    return v * inversesqrt(max(dot(v, v), 1.0e-12));
}

float diffuseTerm(vec3 N, vec3 L, vec3 V)
{
    float D = 0.0;
    if (uDiffuseModel == DIFFUSE_LAMBERT)
    {
        D = clamp(dot(N, L), 0.0, 1.0);
    }
    else if (uDiffuseModel == DIFFUSE_MINNAERT)
    {
        float x = clamp(dot(N, L), 0.0, 1.0) * clamp(dot(N, V), 0.0, 1.0);
        // x > 0: pow(0, 0) is undefined
        D = x > 0.0 ? pow(x, uMinnaertM) : 0.0;
    }
    else if (uDiffuseModel == DIFFUSE_OREN_NAYAR)
    {
        float sigma2 = uOrenNayarSigma2;
        float a = 1.0 - 0.5 * sigma2 / (sigma2 + 0.57);
        float b = 0.45 * sigma2 / (sigma2 + 0.09);
        float NL = clamp(dot(N, L), 0.0, 1.0);
        float dotNV = dot(N, V);
        float NV = clamp(dotNV, 0.0, 1.0);
        // below the horizon the grazing view in V's azimuth; max: V along -N has none
        vec3 tangent = V - N * dotNV;
        vec3 Vd = dotNV < 0.0 ? tangent * inversesqrt(max(dot(tangent, tangent), 1.0e-12)) : V;
        float s = max(0.0, dot(L, Vd) - NL * NV);
        // max: the ratio is 0/0 at N.L = N.V = 0
        D = a * NL + b * s * (NL / max(max(NL, NV), 1.0e-12));
    }
    if (uToon && uDiffuseModel != DIFFUSE_NONE)
    {
        D = uToonDiffuseLevel1 * step(uToonDiffuseStep1, D)
          + uToonDiffuseLevel2 * step(uToonDiffuseStep2, D);
    }
    return D;
}

float specularTerm(vec3 N, vec3 L, vec3 V)
{
    float S = 0.0;
    if (uSpecularModel == SPECULAR_PHONG)
    {
        vec3 Rv = reflect(-V, N);
        // step: no highlight from behind; max: pow(0, 0) is undefined
        S = step(0.0, dot(N, L)) * pow(clamp(dot(Rv, L), 0.0, 1.0), max(uPhongNs, 1.0e-4));
    }
    else if (uSpecularModel == SPECULAR_BLINN_PHONG)
    {
        vec3 H = safeNormalize(L + V);
        S = step(0.0, dot(N, L))
          * pow(clamp(dot(N, H), 0.0, 1.0), max(uBlinnPhongNs, 1.0e-4));
    }
    else if (uSpecularModel == SPECULAR_COOK_TORRANCE)
    {
        vec3 H = safeNormalize(L + V);
        // max: alpha = 0 makes GGX 0/0 (Filament's floor)
        float alpha = max(uCookTorranceRoughness * uCookTorranceRoughness, 0.002025);
        float NoL = clamp(dot(N, L), 0.0, 1.0);
        // max: Smith's visibility divides by N.V at a grazing view
        float NoV = max(dot(N, V), 1.0e-4);
        float NoH = clamp(dot(N, H), 0.0, 1.0);
        float VoH = clamp(dot(V, H), 0.0, 1.0);
        vec3 NxH = cross(N, H);
        float k = alpha / (dot(NxH, NxH) + (NoH * alpha) * (NoH * alpha));
        float ggx = k * k * 0.31830989;
        float a2 = alpha * alpha;
        float vis = 0.5 / (NoL * sqrt((NoV - a2 * NoV) * NoV + a2)
                           + NoV * sqrt((NoL - a2 * NoL) * NoL + a2));
        float x = 1.0 - VoH;
        float x2 = x * x;
        float F = uCookTorranceF0 + (1.0 - uCookTorranceF0) * (x2 * x2 * x);
        S = 3.14159265 * ggx * vis * F * NoL;
    }
    if (uToon && uSpecularModel != SPECULAR_NONE)
    {
        S = step(uToonSpecularStep, S);
    }
    return S;
}

vec3 shade(vec3 L, vec3 radiance, vec3 N, vec3 V)
{
    float D = diffuseTerm(N, L, V);
    float S = specularTerm(N, L, V);
    return radiance * (uKd * D + uKs * S);
}

void main()
{
    vec3 N = safeNormalize(vNormal);
    vec3 V = -safeNormalize(vPosition);
    vec3 color = vec3(0.0);

    vec3 ambient = vec3(0.0);
    for (int i = 0; i < uAmbientCount; ++i)
    {
        ambient += uAmbientColor[i];
    }
    color += uKa * ambient;

    for (int i = 0; i < uDirectionalCount; ++i)
    {
        color += shade(uDirectionalDirection[i], uDirectionalColor[i], N, V);
    }
    for (int i = 0; i < uPositionalCount; ++i)
    {
        vec3 toLight = uPositionalPosition[i] - vPosition;
        float d2 = dot(toLight, toLight);
        // max: a light at the fragment gives L = 0; 1/d^2 stays finite at d = 0
        color += shade(toLight * inversesqrt(max(d2, 1.0e-12)),
                       uPositionalColor[i] / max(d2, 1.0e-4), N, V);
    }
    for (int i = 0; i < uSpotCount; ++i)
    {
        vec3 toLight = uSpotPosition[i] - vPosition;
        float d2 = dot(toLight, toLight);
        vec3 L = toLight * inversesqrt(max(d2, 1.0e-12));
        float t = clamp(dot(-L, uSpotDirection[i]) * uSpotCone[i].x + uSpotCone[i].y, 0.0, 1.0);
        color += shade(L, uSpotColor[i] * (t * t * (3.0 - 2.0 * t) / max(d2, 1.0e-4)), N, V);
    }
    fragColor = vec4(color, 1.0);
}
