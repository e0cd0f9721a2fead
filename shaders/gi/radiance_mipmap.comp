// Radiance to every level, bottom-up: an interior node's radiance is the opacity-weighted mean of its
// children's, and its lobe the radiance-weighted mean of their lobes (its length is the new strength).
#define SVOGI_OCTREE_WRITER
#define SVOGI_NEED_RANGES
#include "../voxel/octree.glsl"
layout(std430, binding = kSsboNodeRadiance) buffer RadianceBlock { uint nodeRadiance[]; };
layout(std430, binding = kSsboNodeLobe) buffer LobeBlock { uint nodeLobe[]; };
layout(local_size_x = kGroupSize) in;

uint threadIndex() {
    return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * kGroupSize + gl_LocalInvocationID.x;
}

void main() {
    uint r = octree.batch.z;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    uint tile = childTile(nodeChild[n]);
    if (tile == 0u) {
        nodeRadiance[n] = 0u;
        return;
    }
    bool childrenAreLeaves = octree.batch.y + 1u == octree.dims.y;
    vec3 radiance = vec3(0.0);
    vec3 lobe = vec3(0.0);
    float weight = 0.0, lum = 0.0;
    for (uint c = 0u; c < 8u; ++c) {
        uint child = tile * 8u + c;
        uint word = nodeChild[child];
        uint aux = nodeLobe[child];
        float o = childrenAreLeaves ? float(word >> kOpacityShift) : float(isotropicOpacity(directionalOpacity(word, aux)));
        if (o <= 0.0) continue;
        vec3 rad = unpackRgb9e5(nodeRadiance[child]);
        vec4 lb = unpackLobe(aux);
        float y = o * dot(rad, vec3(0.2126, 0.7152, 0.0722));
        radiance += o * rad;
        lobe += y * lb.w * lb.xyz;
        weight += o;
        lum += y;
    }
    radiance = weight > 0.0 ? radiance / weight : vec3(0.0);
    float k = lum > 0.0 ? length(lobe) / lum : 0.0;
    vec3 dir = length(lobe) > 0.0 ? normalize(lobe) : vec3(0.0);
    nodeRadiance[n] = packRgb9e5(radiance);
    nodeLobe[n] = (nodeLobe[n] & 0xFFFFu) | packLobe(dir, min(k, 1.0));  // keep the build's opacities
}
