// Light injection, every frame: each leaf's outgoing diffuse radiance, emission + albedo/pi * direct
// irradiance (the sun through its shadow map; point and spot lights with shadows marched through the octree).
#define SVOGI_OCTREE_WRITER
#define SVOGI_NEED_TILEPOS
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_VALUES
#include "../voxel/octree.glsl"
layout(std430, binding = kSsboNodeRadiance) buffer RadianceBlock { uint nodeRadiance[]; };
layout(std430, binding = kSsboTileData) readonly buffer TileDataBlock { uint tileData[]; };
#include "sample.glsl"
#include "../common/lights.glsl"

layout(std140, binding = kUboPassExtra) uniform InjectBlock { InjectParams inject; };
layout(local_size_x = kGroupSize) in;

#include "../voxel/dispatch.glsl"

// Whether an emitting leaf lies inside a closed object, such as the part of a floor panel that a block
// standing on it covers: the first surface that a ray along the leaf's normal meets is seen from behind
// (its leaf's normal points along the ray). No light of it reaches the scene, and the reference sees none;
// but the object is hollow in the octree, and at coarse levels a wide cone's occlusion, averaged over its
// footprint, does not line up with what lies right behind the object's faces, so its voxels glowed through
// (docs/quality.md). A leaf whose fragments' normals disagree (a thin wall's two faces) counts as seen from
// the front. The ray starts in the leaf itself and passes the leaves right beside it that face the same way
// (its surface's other voxels); empty nodes are skipped whole, so it costs a few look-ups.
bool emitterEnclosed(uint self, vec3 centre, vec3 dir) {
    uint L = octree.levels;
    float leaf = octree.side / float(octree.resolution);
    float res = float(octree.resolution);
    for (float t = 0.5 * leaf; t < octree.side;) {
        vec3 u = (centre + dir * t - octree.origin) / leaf;
        if (any(lessThan(u, vec3(0.0))) || any(greaterThanEqual(u, vec3(res)))) return false;
        uvec3 q = uvec3(u);
        uint reached;
        uint node = descend(q, L, reached);
        if (node == kInvalidNode) {  // past the empty node at level `reached`
            float size = octree.side / float(1u << reached);
            float exit = exitDistance(centre, dir, octree.origin + vec3(q >> (L - reached)) * size, size);
            t = max(t + 0.5 * leaf, exit + 1e-3 * leaf);
            continue;
        }
        uint word = nodeChild[node];
        bool planar = leafAgreement(word) >= 0.5;
        float facing = dot(leafNormal(word), dir);  // > 0: the ray meets the leaf's surface from behind
        bool ownSurface = node == self || (t < 1.5 * leaf && planar && facing > 0.7);
        if (nodeOpacity(word) != 0u && !ownSurface) return planar && facing > 0.25;
        t += 0.5 * leaf;
    }
    return false;
}

void main() {
    uint r = octree.range;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    uint word = nodeChild[n];
    if (nodeOpacity(word) == 0u) {
        nodeRadiance[n] = 0u;
        return;
    }
    uint L = octree.levels;
    float leaf = octree.side / float(octree.resolution);
    vec3 centre = octree.origin + (vec3(nodePosition(n, L)) + 0.5) * leaf;
    vec3 albedo = unpackUnorm4x8(nodeAlbedo[n]).rgb;
    vec4 nrm = unpackSnorm4x8(nodeNormal[n]);
    vec3 normal = dot(nrm.xyz, nrm.xyz) > 0.0 ? normalize(nrm.xyz) : vec3(0.0, 1.0, 0.0);
    // The voxel centre can lie up to a voxel behind its surface: look up shadows from in front of it.
    vec3 p = centre + normal * (inject.normalOffset * leaf);

    // With facesMean, the leaf's faces get the mean of their irradiance: the dot product with their mean
    // normal, that is the normalized one's times the agreement (exact where no face turns away from the
    // light). By the normalized mean alone a box edge's voxel (agreement 0.71) gets 1.41 times its two faces'
    // light, and a sunlit roof's edges shine into the room below (docs/quality.md, "The sunlit rooms' excess
    // and deficit"). A thin sheet, whose normals cancel, keeps half: one lit face of two. Planar leaves store
    // agreement 1, the plane of their mean.
    float faces = inject.facesMean != 0u ? max(nrm.w, 0.5) : 1.0;
    vec3 irradiance = vec3(0.0);
    if (frame.sunEnabled != 0u) {
        float nl = max(dot(normal, -frame.sunDirection), 0.0) * faces;
        if (nl > 0.0) {
            float v = inject.sunShadows != 0u ? sunVisibility(p, normal) : 1.0;
            irradiance += frame.sunIlluminance * nl * v;
        }
    }
    for (uint k = 0u; k < frame.punctualLightCount; ++k) {
        vec3 l;
        vec3 e = punctualIrradiance(lights[k], p, l);
        float nl = max(dot(normal, l), 0.0) * faces;
        if (nl <= 0.0) continue;
        float v = 1.0;
        if (inject.punctualShadows != 0u) v = voxelVisibility(p + l * leaf, lights[k].position, L);
        irradiance += e * nl * v;
    }
    // A scene that emits nothing has no node emission (OctreeBuilder::ensureNodeCapacity).
    vec3 emission = octree.emissive != 0u ? unpackRgb9e5(nodeEmission[n]) : vec3(0.0);
    // Only where the leaf's fragments agree on a normal: a panel's own top, not the leaf it shares with the
    // floor below it.
    bool mayBeEnclosed = inject.enclosedEmitters != 0u && emission != vec3(0.0) && nrm.w >= 0.5;
    if (mayBeEnclosed && emitterEnclosed(n, centre, normal)) emission = vec3(0.0);
    nodeRadiance[n] = packRgb9e5(emission + albedo / PI * irradiance);
}
