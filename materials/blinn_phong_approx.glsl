// Blinn-Phong energy normalisation, the usual approximation (ns + 8) / (8pi).
float blinnPhongNormalization(float ns)
{
    return (ns + 8.0) * 0.039788736; // 1 / (8pi)
}
