// Rectangle light, specular incidence: the representative point nearest the reflected ray
// R = reflect(-V, N), and colour / area x the solid angle omega times (alpha / alpha')^2 with
// alpha' = saturate(alpha + sqrt(omega / pi) / 2): a sphere's widening (r / (2 d)) at the
// angular radius of a disc of the same solid angle, so the widened lobe keeps its energy.
vec3 rectSpecularL(vec3 P, vec3 N, vec3 V, vec3 position, vec3 u, vec3 v) { return rectNearestL(P, reflect(-V, N), position, u, v); }

vec3 rectSpecularRadiance(vec3 P, float alpha, vec3 position, vec3 u, vec3 v, vec3 color)
{
    float ratio = rectSolidAngleRatio(P, position, u, v);
    float omega = ratio * rectArea(u, v);
    // alpha > 0 (every lobe width is floored), so alpha' >= alpha > 0
    float widen = alpha / saturate(alpha + 0.5 * sqrt(omega * INV_PI));
    // min: an overflow stops at MAX_VALUE, so radiance * 0 stays 0 (inf * 0 is NaN)
    return min(color * (ratio * widen * widen), MAX_VALUE);
}
