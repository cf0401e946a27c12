// Reinhard (2002), per channel: x / (1 + x); 1 is never reached, so nothing clips.
vec3 toneMapReinhard(vec3 x)
{
    x = max(x, 0.0);
    return x / (1.0 + x);
}
