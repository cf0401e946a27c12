#version 450 core
// Hand-written, scene 5: toon steps over Lambert + Phong under 2 spot lights.

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform vec3 uKd;
uniform vec3 uKs;
uniform float uPhongNs;
uniform float uToonDiffuseStep1;
uniform float uToonDiffuseLevel1;
uniform float uToonDiffuseStep2;
uniform float uToonDiffuseLevel2;
uniform float uToonSpecularStep;
uniform vec3 uSpotPosition[2]; // camera space
uniform vec3 uSpotDirection[2]; // unit, camera space
uniform vec2 uSpotCone[2]; // (scale, offset) of the smoothstep, from the CPU
uniform vec3 uSpotColor[2];

layout(location = 0) out vec4 fragColor;

void main()
{
    // max: normalize(0) is NaN; inversesqrt of the floored squared length instead
    vec3 N = vNormal * inversesqrt(max(dot(vNormal, vNormal), 1.0e-12));
    vec3 V = -(vPosition * inversesqrt(max(dot(vPosition, vPosition), 1.0e-12)));
    vec3 Rv = reflect(-V, N);
    // max: pow(0, 0) is undefined
    float ns = max(uPhongNs, 1.0e-4);
    vec3 color = vec3(0.0);
    for (int i = 0; i < 2; ++i)
    {
        vec3 toLight = uSpotPosition[i] - vPosition;
        float d2 = dot(toLight, toLight);
        vec3 L = toLight * inversesqrt(max(d2, 1.0e-12));
        float t = clamp(dot(-L, uSpotDirection[i]) * uSpotCone[i].x + uSpotCone[i].y, 0.0, 1.0);
        // max: 1/d^2 stays finite at d = 0
        vec3 radiance = uSpotColor[i] * (t * t * (3.0 - 2.0 * t) / max(d2, 1.0e-4));
        float NL = dot(N, L);
        float D = clamp(NL, 0.0, 1.0);
        D = uToonDiffuseLevel1 * step(uToonDiffuseStep1, D)
          + uToonDiffuseLevel2 * step(uToonDiffuseStep2, D);
        float S = step(0.0, NL) * pow(clamp(dot(Rv, L), 0.0, 1.0), ns);
        S = step(uToonSpecularStep, S);
        color += radiance * (uKd * D + uKs * S);
    }
    fragColor = vec4(color, 1.0);
}
