// Cook-Torrance's lobe width for an extended light: GGX's alpha (max: as cookTorranceView)
float cookTorranceWidth(float roughness) { return max(roughness * roughness, MIN_GGX_ALPHA); }
