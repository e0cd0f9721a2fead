// Radiance to every level, bottom-up (Crassin et al. 2011's anisotropic mipmap): for each of the 6 axis
// directions, each column of two children is composited front to back as a ray travelling that way meets
// them, and the node's directional radiance is the mean over its 4 columns. Written to the node's tile record.
#define SVOGI_OCTREE_WRITER
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_TILEDATA
#define SVOGI_NEED_VALUES
#include "../voxel/octree.glsl"
layout(std430, binding = kSsboNodeRadiance) buffer RadianceBlock { uint nodeRadiance[]; };
layout(local_size_x = kGroupSize) in;

#include "../voxel/dispatch.glsl"

// A child as a ray travelling along face direction `face` (0 +x, 1 -x, ...) sees it: premultiplied, opacity.
vec4 childSeen(uint child, uint face, bool leaf) {
    uint word = nodeChild[child];
    if (leaf) {
        const vec3 kFaces[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1),
                                       vec3(0, 0, -1));
        float a = float(leafAxisOpacity(nodeOpacity(word), nodeNormal[child])[face / 2u]) / 255.0;
        return vec4(a * leafFacing(word, kFaces[face]) * unpackRgb9e5(nodeRadiance[child]), a);
    }
    uint tile = childTile(word);
    if (tile == 0u) return vec4(0.0);
    uint base = tile * kTileDataWords;
    float a = float(unpackOpacity3(tileData[base + kTileOpacityWord])[face / 2u]) / 255.0;
    return vec4(a * unpackRgb9e5(tileData[base + face]), a);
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
    bool leaves = octree.batch.y + 1u == octree.dims.y;
    vec3 mean = vec3(0.0);
    for (uint face = 0u; face < 6u; ++face) {
        uint bit = 1u << (face / 2u);
        bool positive = (face & 1u) == 0u;
        vec3 c = vec3(0.0);
        float a = 0.0;
        for (uint k = 0u; k < 8u; ++k) {
            if ((k & bit) != 0u) continue;
            vec4 nearS = childSeen(tile * 8u + (positive ? k : (k | bit)), face, leaves);
            vec4 farS = childSeen(tile * 8u + (positive ? (k | bit) : k), face, leaves);
            c += nearS.rgb + (1.0 - nearS.a) * farS.rgb;
            a += 1.0 - (1.0 - nearS.a) * (1.0 - farS.a);
        }
        vec3 radiance = a > 0.0 ? c / a : vec3(0.0);
        tileData[tile * kTileDataWords + face] = packRgb9e5(radiance);
        mean += radiance / 6.0;
    }
    nodeRadiance[n] = packRgb9e5(mean);  // for views and tools; tracing reads the directional values
}
