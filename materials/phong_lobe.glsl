// Phong's lobe width for an extended light: the Beckmann alpha of Blinn-Phong with 4 ns, the
// exponent whose lobe around R is as wide, sqrt(2 / (4 ns + 2)); clamp: as phong
float phongWidth(float ns)
{
    return inversesqrt(2.0 * clamp(ns, MIN_EXPONENT, MAX_EXPONENT) + 1.0);
}
