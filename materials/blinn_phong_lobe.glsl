// Blinn-Phong's lobe width for an extended light: the Beckmann alpha of the same exponent,
// sqrt(2 / (ns + 2)) (Walter et al. 2007); clamp: as blinnPhong
float blinnPhongWidth(float ns)
{
    return sqrt(2.0 / (clamp(ns, MIN_EXPONENT, MAX_EXPONENT) + 2.0));
}
