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

void main() {
    uint r = octree.range;
    uint i = threadIndex();
    if (i >= 8u * ranges[r].tileCount) return;
    uint n = ranges[r].firstTile * 8u + i;
    uint tile = childTile(nodeChild[n]);
    if (tile == 0u) {
        nodeRadiance[n] = 0u;
        return;
    }
    bool leaves = octree.level + 1u == octree.levels;
    // Each child's words once: its axis opacities and (leaves) radiance; interior children's directional
    // radiance is read per face below.
    uint words[8], childTiles[8];
    vec3 opacity[8], leafRadiance[8];
    for (uint k = 0u; k < 8u; ++k) {
        uint child = tile * 8u + k;
        uint word = nodeChild[child];
        words[k] = word;
        childTiles[k] = leaves ? 0u : childTile(word);
        leafRadiance[k] = vec3(0.0);
        if (leaves) {
            opacity[k] = vec3(leafAxisOpacity(nodeOpacity(word), nodeNormal[child])) / 255.0;
            leafRadiance[k] = unpackRgb9e5(nodeRadiance[child]);
        } else {
            opacity[k] = childTiles[k] == 0u
                             ? vec3(0.0)
                             : vec3(unpackOpacity3(tileData[childTiles[k] * kTileDataWords + kTileOpacityWord])) / 255.0;
        }
    }
    const vec3 kFaces[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1),
                                   vec3(0, 0, -1));
    vec3 mean = vec3(0.0);
    for (uint face = 0u; face < 6u; ++face) {
        uint axis = face / 2u, bit = 1u << axis;
        bool positive = (face & 1u) == 0u;
        // What a ray travelling along this face direction sees of each child: premultiplied radiance.
        vec3 seen[8];
        for (uint k = 0u; k < 8u; ++k) {
            float a = opacity[k][axis];
            if (a <= 0.0)
                seen[k] = vec3(0.0);
            else if (leaves)
                seen[k] = a * leafFacing(words[k], kFaces[face]) * leafRadiance[k];
            else
                seen[k] = a * unpackRgb9e5(tileData[childTiles[k] * kTileDataWords + face]);
        }
        vec3 c = vec3(0.0);
        float a = 0.0;
        for (uint k = 0u; k < 8u; ++k) {
            if ((k & bit) != 0u) continue;
            uint nearK = positive ? k : (k | bit), farK = positive ? (k | bit) : k;
            c += seen[nearK] + (1.0 - opacity[nearK][axis]) * seen[farK];
            a += 1.0 - (1.0 - opacity[nearK][axis]) * (1.0 - opacity[farK][axis]);
        }
        vec3 radiance = a > 0.0 ? c / a : vec3(0.0);
        tileData[tile * kTileDataWords + face] = packRgb9e5(radiance);
        mean += radiance / 6.0;
    }
    nodeRadiance[n] = packRgb9e5(mean);  // for views and tools; tracing reads the directional values
}
