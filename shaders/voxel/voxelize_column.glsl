// One column of voxel fragments, shared by both voxelizers: the voxels along the dominant axis above one pixel
// of the projected plane that a triangle touches (conservative), or the one at the pixel centre's depth
// (thin), appended to the fragment list. The raster path calls it per fragment, the compute path per column of
// a triangle's bounds. Needs the fragment and counter blocks and the materials declared before inclusion.
// With SVOGI_OCCUPANCY (OctreeBuilder's up-front node check) it sets each touched voxel's bit in `occupancy`
// instead, and reads no material.
//
// The mode and whether the scene emits are compiled in (OctreeBuilder::voxelizerDefines), not read from the
// parameters: llvmpipe runs both sides of a branch on a uniform, and the emission texture read alone was a
// fifth of the voxelization of a scene that emits nothing (docs/performance.md).
#if !defined(SVOGI_VOXELIZE_THIN) || !defined(SVOGI_SCENE_EMITS)
#error "the voxelizer is compiled with SVOGI_VOXELIZE_THIN and SVOGI_SCENE_EMITS (OctreeBuilder)"
#endif
const bool kVoxelizeThinMode = SVOGI_VOXELIZE_THIN != 0;
#include "tribox.glsl"

uvec3 unswizzle(uvec3 v, uint axis) { return axis == 0u ? v.zxy : (axis == 1u ? v.yzx : v); }

#ifndef SVOGI_OCCUPANCY
void storeFragment(uint i, uvec3 voxel, uint albedo, uint normal, uint emission) {
    if (i >= counters.fragmentCapacity) return;  // counted: the build grows the list and redoes the batch
    fragments[i].pos = fragmentPosWord(voxel);
    fragments[i].albedo = albedo;
    fragments[i].normal = (normal & 0xFFFFFFu) | fragmentPosHighBits(voxel);
    fragments[i].emission = emission;
}
#endif

// The share of the pixel square [pixel, pixel + 1]^2 that the projected triangle covers: per edge, the part of
// the square on the triangle's side of it (linear in the centre's distance to the edge, exact for axis-aligned
// edges), multiplied over the three edges and capped by the triangle's own area. Clipping the triangle to the
// pixel exactly doubled the voxelization time on llvmpipe.
float pixelCoverage(vec3 t0, vec3 t1, vec3 t2, vec2 pixel) {
    vec2 c = pixel + 0.5;
    vec2 p[3] = vec2[3](t0.xy, t1.xy, t2.xy);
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

// A hair of slack so that a triangle lying exactly on a voxel face counts for both voxels.
const float kVoxelSlack = 1e-4;

// The column's candidate voxels for a triangle t0, t1, t2 in swizzled voxel coordinates (z the dominant axis;
// `box` its overlap test, set up by setupTriangleBoxTest with kVoxelSlack): z0 + k for k < 3, its depth zc at
// the pixel centre and the reach of its depth range over the pixel.
struct ColumnSpan {
    int z0, z1;  // the candidates (none when z1 < z0)
    float zc, reach;
};

ColumnSpan columnSpan(TriangleBoxTest box, vec3 t0, vec2 pixel) {
    float res = float(octree.resolution);
    ColumnSpan s;
    s.zc = t0.z + dot(box.slope, pixel + 0.5 - t0.xy);
    s.reach = 0.5 * (abs(box.slope.x) + abs(box.slope.y));
    s.z0 = kVoxelizeThinMode ? int(floor(s.zc)) : int(max(floor(s.zc - s.reach - 1e-3), 0.0));
    s.z1 = kVoxelizeThinMode ? s.z0 : int(min(floor(s.zc + s.reach + 1e-3), res - 1.0));
    if (s.z0 < 0 || s.z1 >= int(res)) s.z1 = s.z0 - 1;
    return s;
}

// The voxels of the column that the triangle touches: bit k for voxel s.z0 + k (at most 3: |slope| <= 1).
uint touchedVoxels(TriangleBoxTest box, vec2 pixel, ColumnSpan s) {
    if (s.z1 < s.z0) return 0u;
    if (kVoxelizeThinMode) return 1u;
    if (!columnOverlaps(box, pixel - kVoxelSlack)) return 0u;
    uint touched = 0u;
    for (int z = s.z0; z <= s.z1; ++z)
        if (voxelOverlaps(box, vec3(pixel, float(z)) - kVoxelSlack)) touched |= 1u << (z - s.z0);
    return touched;
}

// Where emitColumn writes: `slot`, the next of the places its caller reserved for a block of columns, or
// kOwnSlots: the column takes its own with one atomic.
const uint kOwnSlots = 0xFFFFFFFFu;

// The fragments of the column's `touched` voxels (touchedVoxels), with the triangle's material `m` (read once
// per triangle by the caller) and its values at the pixel centre (uv and its gradients per pixel of the
// projected plane), written from `slot` on (advanced past them), or from slots of their own (kOwnSlots).
void emitColumn(vec3 t0, vec3 t1, vec3 t2, uint axis, vec2 pixel, ColumnSpan s, uint touched, GpuMaterial m,
                vec3 interpolatedNormal, vec2 uv, vec2 uvDx, vec2 uvDy, inout uint slot) {
    const bool thin = kVoxelizeThinMode;
    int z0 = s.z0, z1 = s.z1;
    float zc = s.zc, reach = s.reach;
#ifdef SVOGI_OCCUPANCY
    for (int z = z0; z <= z1; ++z)
        if ((touched & (1u << (z - z0))) != 0u) {
            uvec3 v = unswizzle(uvec3(uvec2(pixel), uint(z)), axis);
            uint bit = v.x + octree.resolution * (v.y + octree.resolution * v.z);  // < 2^30 (OctreeBuilder)
            atomicOr(occupancy[bit >> 5], 1u << (bit & 31u));
        }
#else
    vec4 base = materialBaseColor(m, uv, uvDx, uvDy);
    if (octree.alphaTest != 0u && alphaMasked(m, base.a)) return;
    float coverage = m.alphaMode == kAlphaBlend ? base.a : 1.0;
    uint albedo = packUnorm4x8(vec4(clamp(base.rgb, 0.0, 1.0), coverage));
    uint normal = packSnorm4x8(vec4(normalize(interpolatedNormal), 0.0));
#if SVOGI_SCENE_EMITS
    vec3 e = clamp(materialEmission(m, uv, uvDx, uvDy) / octree.maxEmission, 0.0, 1.0);
    uvec3 eq = uvec3(e * float(kEmissionQuant) + 0.5);
    uint emission = eq.x | (eq.y << 10) | (eq.z << 20);
#else
    const uint emission = 0u;  // every material's emission is 0
#endif
    if (thin) {
        uint i = slot == kOwnSlots ? atomicAdd(counters.fragmentCount, 1u) : slot++;
        storeFragment(i, unswizzle(uvec3(uvec2(pixel), uint(z0)), axis), albedo, normal, emission);
        return;
    }
    // Each voxel's coverage: the triangle's area in the pixel times the share of the triangle's depth range
    // over the pixel that falls in the voxel (never 0: the voxel is touched). Without it, every voxel that
    // conservative voxelization adds around a thin object would count as fully covered, and a 3 cm emitter
    // panel at 1.7 cm voxels would glow from 5 cm of sides.
    float area = pixelCoverage(t0, t1, t2, pixel) * coverage;
    uint i = slot == kOwnSlots ? atomicAdd(counters.fragmentCount, uint(bitCount(touched))) : slot;
    if (slot != kOwnSlots) slot += uint(bitCount(touched));
    for (int z = z0; z <= z1; ++z)
        if ((touched & (1u << (z - z0))) != 0u) {
            float share = reach > 1e-3
                              ? clamp((min(zc + reach, float(z + 1)) - max(zc - reach, float(z))) / (2.0 * reach), 0.0, 1.0)
                              : (z == int(floor(zc)) ? 1.0 : 0.0);
            uint q = max(uint(area * share * 255.0 + 0.5), 1u);
            storeFragment(i++, unswizzle(uvec3(uvec2(pixel), uint(z)), axis), (albedo & 0xFFFFFFu) | (q << 24),
                          normal, emission);
        }
#endif
}

// The column's fragments, as the raster path makes them (one fragment shader invocation per column).
void voxelizeColumn(TriangleBoxTest box, vec3 t0, vec3 t1, vec3 t2, uint axis, vec2 pixel, GpuMaterial m,
                    vec3 interpolatedNormal, vec2 uv, vec2 uvDx, vec2 uvDy) {
    ColumnSpan s = columnSpan(box, t0, pixel);
    uint touched = touchedVoxels(box, pixel, s);
    uint slot = kOwnSlots;
    if (touched != 0u)
        emitColumn(t0, t1, t2, axis, pixel, s, touched, m, interpolatedNormal, uv, uvDx, uvDy, slot);
}
