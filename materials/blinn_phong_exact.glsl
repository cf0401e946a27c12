// Blinn-Phong energy normalisation, exact: (ns + 2)(ns + 4) / (8pi (2^(-ns/2) + ns)).
float blinnPhongNormalization(float ns)
{
    // (ns + 2) / (2^(-ns/2) + ns) first, a ratio in [1, 2]: the product (ns + 2)(ns + 4)
    // overflows fp16 past ns = 252; exp2 of a large negative number is 0, never a NaN,
    // and the sum is >= 1 for ns >= 0
    return (ns + 2.0) / (exp2(-0.5 * ns) + ns) * (ns + 4.0) * 0.039788736; // 1 / (8pi)
}
