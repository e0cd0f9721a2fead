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

    vec3 irradiance = vec3(0.0);
    if (frame.sunEnabled != 0u) {
        float nl = max(dot(normal, -frame.sunDirection), 0.0);
        if (nl > 0.0) {
            float v = inject.sunShadows != 0u ? sunVisibility(p, normal) : 1.0;
            irradiance += frame.sunIlluminance * nl * v;
        }
    }
    for (uint k = 0u; k < frame.punctualLightCount; ++k) {
        vec3 l;
        vec3 e = punctualIrradiance(lights[k], p, l);
        float nl = max(dot(normal, l), 0.0);
        if (nl <= 0.0) continue;
        float v = 1.0;
        if (inject.punctualShadows != 0u) v = voxelVisibility(p + l * leaf, lights[k].position, L);
        irradiance += e * nl * v;
    }
    // A scene that emits nothing has no node emission (OctreeBuilder::ensureNodeCapacity).
    vec3 emission = octree.emissive != 0u ? unpackRgb9e5(nodeEmission[n]) : vec3(0.0);
    nodeRadiance[n] = packRgb9e5(emission + albedo / PI * irradiance);
}
