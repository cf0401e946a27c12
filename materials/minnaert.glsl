// Minnaert diffuse: D = (N*L * N*V)^m, darker towards the limb (course 4.3).
float minnaert(vec3 N, vec3 L, vec3 V, float m)
{
    float x = clamp(dot(N, L), 0.0, 1.0) * clamp(dot(N, V), 0.0, 1.0);
    // x > 0: pow(0, 0) is undefined (GLSL spec); grazing or back-lit gets no light
    return x > 0.0 ? pow(x, m) : 0.0;
}
