// The surface a traced pixel holds light for, as the spread trace records it (gi/reproject.comp) and reads
// it (gi/fill_holes.comp): world position as three float words, the normal octahedral in two snorm16.
const uint kNoSurface = 0x80008000u;  // the normal word of the sky: packSnorm2x16 never writes -32768

vec2 octEncode(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.xy;
    if (n.z < 0.0) e = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return e;
}
vec3 octDecode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}

uvec4 packSurface(vec3 p, vec3 n) { return uvec4(floatBitsToUint(p), packSnorm2x16(octEncode(n))); }
vec3 surfacePosition(uvec4 s) { return uintBitsToFloat(s.xyz); }
vec3 surfaceNormal(uvec4 s) { return octDecode(unpackSnorm2x16(s.w)); }
