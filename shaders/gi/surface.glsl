// The surface a traced pixel holds light for, as the spread trace records it (gi/reproject.comp) and reads
// it (gi/fill_holes.comp): world position as three float words, the normal octahedral in two snorm16.
#include "../common/octahedral.glsl"

const uint kNoSurface = 0x80008000u;  // the normal word of the sky: packSnorm2x16 never writes -32768

uvec4 packSurface(vec3 p, vec3 n) { return uvec4(floatBitsToUint(p), packSnorm2x16(octEncode(n))); }
vec3 surfacePosition(uvec4 s) { return uintBitsToFloat(s.xyz); }
vec3 surfaceNormal(uvec4 s) { return octDecode(unpackSnorm2x16(s.w)); }
