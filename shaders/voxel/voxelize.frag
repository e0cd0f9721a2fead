// Voxelization: the voxels of this pixel's column that the triangle touches become voxel fragments, appended
// to the fragment list through an atomic counter. Conservative mode tests each candidate voxel of the column
// exactly against the triangle and records how much of the voxel the triangle covers; thin mode takes the one
// voxel at the pixel centre's depth.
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

// The share of the pixel square [pixel, pixel + 1]^2 that the projected triangle covers: per edge, the part of
// the square on the triangle's side of it (linear in the centre's distance to the edge, exact for axis-aligned
// edges), multiplied over the three edges and capped by the triangle's own area. Clipping the triangle to the
// pixel exactly doubled the voxelization time on llvmpipe.
float pixelCoverage(vec2 pixel) {
    vec2 c = pixel + 0.5;
    vec2 p[3] = vec2[3](gTri0.xy, gTri1.xy, gTri2.xy);
    float area2 = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
    float s = area2 > 0.0 ? 1.0 : -1.0;
    float inside = 1.0;
    for (int i = 0; i < 3; ++i) {
        vec2 a = p[i], b = p[(i + 1) % 3];
        vec2 n = s * vec2(b.y - a.y, a.x - b.x);  // outward normal
        float l1 = abs(n.x) + abs(n.y);
        if (l1 <= 0.0) continue;
        inside *= clamp(0.5 - dot(n, c - a) / l1, 0.0, 1.0);
    }
    return min(inside, 0.5 * abs(area2));
}

void main() {
    vec2 pixel = floor(gl_FragCoord.xy);
    if (pixel.x + 1.0 < gBox.x || pixel.y + 1.0 < gBox.y || pixel.x > gBox.z || pixel.y > gBox.w) discard;

    GpuMaterial m = materials[gMaterial];
    vec4 base = materialBaseColor(m, gUv, dFdx(gUv), dFdy(gUv));
    if (octree.alphaTest != 0u && alphaMasked(m, base.a)) discard;
    float coverage = m.alphaMode == kAlphaBlend ? base.a : 1.0;
    uint albedo = packUnorm4x8(vec4(clamp(base.rgb, 0.0, 1.0), coverage));
    vec3 n = normalize(gNormal);
    uint normal = packSnorm4x8(vec4(n, 0.0));
    vec3 e = clamp(materialEmission(m, gUv, dFdx(gUv), dFdy(gUv)) / octree.maxEmission, 0.0, 1.0);
    uvec3 eq = uvec3(e * float(kEmissionQuant) + 0.5);
    uint emission = eq.x | (eq.y << 10) | (eq.z << 20);

    float res = float(octree.resolution);
    vec3 tn = cross(gTri1 - gTri0, gTri2 - gTri0);
    vec2 slope = -tn.xy / tn.z;  // dz/dx, dz/dy of the triangle's plane (|slope| <= 1: z is dominant)
    vec2 centre = pixel + 0.5;
    float zc = gTri0.z + dot(slope, centre - gTri0.xy);
    if (octree.voxelization == kVoxelizeThin) {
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
    // Each voxel's coverage: the triangle's area in the pixel times the share of the triangle's depth range
    // over the pixel that falls in the voxel (never 0: the voxel is touched). Without it, every voxel that
    // conservative voxelization adds around a thin object would count as fully covered, and a 3 cm emitter
    // panel at 1.7 cm voxels would glow from 5 cm of sides.
    float area = pixelCoverage(pixel) * coverage;
    uint slot = atomicAdd(counters.fragmentCount, uint(bitCount(touched)));  // one atomic per pixel
    for (int z = z0; z <= z1; ++z)
        if ((touched & (1u << (z - z0))) != 0u) {
            float share = reach > 1e-3
                              ? clamp((min(zc + reach, float(z + 1)) - max(zc - reach, float(z))) / (2.0 * reach), 0.0, 1.0)
                              : (z == int(floor(zc)) ? 1.0 : 0.0);
            uint q = max(uint(area * share * 255.0 + 0.5), 1u);
            store(slot++, unswizzle(uvec3(uvec2(pixel), uint(z)), gAxis), (albedo & 0xFFFFFFu) | (q << 24), normal,
                  emission);
        }
}
