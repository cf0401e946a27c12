// Blinn-Phong specular: S = norm(ns)*(N*H)^ns with H halfway between L and V (course 4.3).
float blinnPhong(vec3 N, vec3 L, vec3 H, float ns)
{
    float dotNH = clamp(dot(N, H), 0.0, 1.0);
    // step: no highlight from a light behind the surface
    // max: pow(0, 0) is undefined (GLSL spec); ns -> 0 tends to S = 1
    return step(0.0, dot(N, L)) * blinnPhongNormalization(ns) * pow(dotNH, max(ns, MIN_EXPONENT));
}
