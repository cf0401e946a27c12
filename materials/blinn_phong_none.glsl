// Blinn-Phong without normalisation: the course's S = (N*H)^ns.
float blinnPhongNormalization(float ns)
{
    return 1.0;
}
