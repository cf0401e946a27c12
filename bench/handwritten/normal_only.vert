#version 450 core
// Hand-written: what a scene with no V and no point light needs, the normal only.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uMatP;
uniform mat4 uMatVM;
uniform mat3 uMatN;

layout(location = 0) out vec3 vNormal; // camera space, not unit length

void main()
{
    vNormal = uMatN * aNormal;
    gl_Position = uMatP * (uMatVM * vec4(aPosition, 1.0));
}
