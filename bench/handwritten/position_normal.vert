#version 450 core
// Hand-written: camera-space position and normal, for V and point lights.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uMatP;
uniform mat4 uMatVM;
uniform mat3 uMatN;

layout(location = 0) out vec3 vPosition; // camera space
layout(location = 1) out vec3 vNormal; // camera space, not unit length

void main()
{
    vec4 position = uMatVM * vec4(aPosition, 1.0);
    vPosition = position.xyz;
    vNormal = uMatN * aNormal;
    gl_Position = uMatP * position;
}
