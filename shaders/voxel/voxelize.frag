// Voxelization: the voxels of this pixel's column that the triangle touches become voxel fragments, appended
// to the fragment list through an atomic counter. Conservative mode tests each candidate voxel of the column
// exactly against the triangle; thin mode takes the one voxel at the pixel centre's depth.
#define SVOGI_NO_CHILD
#include "octree.glsl"
#include "tribox.glsl"
#include "../common/material.glsl"

layout(std430, binding = kSsboFragments) writeonly buffer FragmentBlock { VoxelFragment fragments[]; };
layout(std430, binding = kSsboCounters) coherent buffer CounterBlock { BuildCounters counters; };

layout(location = 0) in vec3 gNormal;
layout(location = 1) in vec2 gUv;
layout(location = 2) flat in uint gMaterial;
layout(location = 3) flat in uint gAxis;
layout(location = 4) flat in vec3 gTri0;
layout(location = 5) flat in vec3 gTri1;
layout(location = 6) flat in vec3 gTri2;
layout(location = 7) flat in vec4 gBox;

uvec3 unswizzle(uvec3 v, uint axis) { return axis == 0u ? v.zxy : (axis == 1u ? v.yzx : v); }

void store(uint i, uvec3 voxel, uint albedo, uint normal, uint emission) {
    if (i >= counters.fragmentCapacity) return;  // counted: the build grows the list and redoes the batch
    fragments[i].posXY = voxel.x | (voxel.y << 16);
    fragments[i].posZ = voxel.z;
    fragments[i].albedo = albedo;
    fragments[i].normal = normal;
    fragments[i].emission = emission;
}

void main() {
    vec2 pixel = floor(gl_FragCoord.xy);
    if (pixel.x + 1.0 < gBox.x || pixel.y + 1.0 < gBox.y || pixel.x > gBox.z || pixel.y > gBox.w) discard;

    GpuMaterial m = materials[gMaterial];
    vec4 base = materialBaseColor(m, gUv, dFdx(gUv), dFdy(gUv));
    if (octree.dims.w != 0u && alphaMasked(m, base.a)) discard;
    float coverage = m.flags.x == kAlphaBlend ? base.a : 1.0;
    uint albedo = packUnorm4x8(vec4(clamp(base.rgb, 0.0, 1.0), coverage));
    vec3 n = normalize(gNormal);
    uint normal = packSnorm4x8(vec4(n, 0.0));
    vec3 e = clamp(materialEmission(m, gUv, dFdx(gUv), dFdy(gUv)) / octree.emission.x, 0.0, 1.0);
    uvec3 eq = uvec3(e * float(kEmissionQuant) + 0.5);
    uint emission = eq.x | (eq.y << 10) | (eq.z << 20);

    float res = float(octree.dims.x);
    vec3 tn = cross(gTri1 - gTri0, gTri2 - gTri0);
    vec2 slope = -tn.xy / tn.z;  // dz/dx, dz/dy of the triangle's plane (|slope| <= 1: z is dominant)
    vec2 centre = pixel + 0.5;
    float zc = gTri0.z + dot(slope, centre - gTri0.xy);
    if (octree.dims.z == 0u) {
        float z = floor(zc);
        if (z >= 0.0 && z < res)
            store(atomicAdd(counters.fragmentCount, 1u), unswizzle(uvec3(uvec2(pixel), uint(z)), gAxis), albedo, normal, emission);
        return;
    }
    float reach = 0.5 * (abs(slope.x) + abs(slope.y));
    int z0 = int(max(floor(zc - reach - 1e-3), 0.0));
    int z1 = int(min(floor(zc + reach + 1e-3), res - 1.0));
    // A hair of slack so that a triangle lying exactly on a voxel face counts for both voxels.
    const vec3 halfSize = vec3(0.5 + 1e-4);
    uint touched = 0u;  // bit k: voxel z0 + k (at most 3 candidates: |slope| <= 1)
    for (int z = z0; z <= z1; ++z)
        if (triangleOverlapsBox(gTri0, gTri1, gTri2, vec3(centre, float(z) + 0.5), halfSize)) touched |= 1u << (z - z0);
    if (touched == 0u) return;
    uint slot = atomicAdd(counters.fragmentCount, uint(bitCount(touched)));  // one atomic per pixel
    for (int z = z0; z <= z1; ++z)
        if ((touched & (1u << (z - z0))) != 0u)
            store(slot++, unswizzle(uvec3(uvec2(pixel), uint(z)), gAxis), albedo, normal, emission);
}
