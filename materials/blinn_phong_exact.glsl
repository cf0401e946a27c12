// Blinn-Phong energy normalisation, exact: (ns + 2)(ns + 4) / (8pi (2^(-ns/2) + ns)).
float blinnPhongNormalization(float ns)
{
    // exp2 of a large negative number is 0, never a NaN; the sum is >= 1 for ns >= 0
    return (ns + 2.0) * (ns + 4.0) * 0.039788736 / (exp2(-0.5 * ns) + ns); // 1 / (8pi)
}
