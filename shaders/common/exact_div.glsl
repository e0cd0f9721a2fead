// Integer division without an integer divide (no dependencies: tests/gpu/ShaderTest.cpp compiles it alone).
// floor(a / b) for a < 2^31 and a quotient below 2^20: a float estimate, then one correction step each way.
// Exact, and cheaper than an integer division on llvmpipe, which has no vector form of it and divides lane by
// lane: the mipmap took a fifth less time with it (docs/performance.md).
uint exactDiv(uint a, uint b) {
    uint q = uint(float(a) / float(b));
    if (q * b > a) --q;
    else if (a - q * b >= b) ++q;
    return q;
}
uvec3 exactDiv(uvec3 a, uint b) { return uvec3(exactDiv(a.x, b), exactDiv(a.y, b), exactDiv(a.z, b)); }
