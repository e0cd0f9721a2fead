// Debug view: the nodes of one octree level as boxes (solid or wireframe), or the fragment list as points.
#define SVOGI_NEED_TILEPOS
#define SVOGI_NEED_RANGES
#define SVOGI_NEED_VALUES
#include "octree.glsl"

layout(std430, binding = kSsboFragments) readonly buffer FragmentBlock { VoxelFragment fragments[]; };
layout(std430, binding = kSsboNodeRadiance) readonly buffer RadianceBlock { uint nodeRadiance[]; };

layout(location = kLocDebugRange) uniform uint uRange;
layout(location = kLocDebugLevel) uniform uint uLevel;
layout(location = kLocDebugColor) uniform uint uColor;
layout(location = kLocDebugMode) uniform uint uMode;
layout(location = kLocDebugViewProj) uniform mat4 uViewProj;

layout(location = 0) out vec3 vColor;

const vec3 kCorners[8] = vec3[8](vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(1, 1, 0),
                                 vec3(0, 0, 1), vec3(1, 0, 1), vec3(0, 1, 1), vec3(1, 1, 1));
// 12 triangles (two per face, with the face index for shading) and 12 edges.
const int kTriangles[36] = int[36](0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                   2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5);
const int kEdges[24] = int[24](0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7);
const float kFaceShade[6] = float[6](0.7, 0.8, 0.55, 1.0, 0.62, 0.9);

vec3 levelColor(uint level) {
    const vec3 palette[6] = vec3[6](vec3(0.9, 0.3, 0.25), vec3(0.95, 0.65, 0.2), vec3(0.85, 0.85, 0.25),
                                    vec3(0.35, 0.8, 0.35), vec3(0.3, 0.6, 0.95), vec3(0.65, 0.4, 0.9));
    return palette[level % 6u];
}

void hide() {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume
    vColor = vec3(0.0);
}

void main() {
    uint mode = uMode;
    vec3 albedo, normal, radiance = vec3(0.0);  // radiance: unshaded, so that it reads as the light it is
    vec3 cell;
    float size;
    uint level = uLevel;
    if (mode == kDebugModePoints) {
        VoxelFragment f = fragments[gl_InstanceID];
        cell = vec3(fragmentPosition(f)) + 0.5;
        size = octree.side / float(octree.resolution);
        albedo = unpackUnorm4x8(f.albedo).rgb;
        normal = unpackSnorm4x8(f.normal & 0xFFFFFFu).xyz;
        level = octree.levels;
        gl_PointSize = 2.0;
        gl_Position = uViewProj * vec4(octree.origin + cell * size, 1.0);
    } else {
        uint node = ranges[uRange].firstTile * 8u + uint(gl_InstanceID);
        if (level == 0u && node != 0u) { hide(); return; }
        uint word = nodeChild[node];
        if (nodeOpacity(word) == 0u && childTile(word) == 0u) { hide(); return; }
        int v = gl_VertexID;
        if (mode == kDebugModeWireframe && v >= 24) { hide(); return; }
        int corner = mode == kDebugModeWireframe ? kEdges[v] : kTriangles[v];
        size = octree.side / float(1u << level);
        vec3 p = vec3(nodePosition(node, level)) + kCorners[corner];
        gl_Position = uViewProj * vec4(octree.origin + p * size, 1.0);
        albedo = unpackUnorm4x8(nodeAlbedo[node]).rgb;
        normal = unpackSnorm4x8(nodeNormal[node]).xyz;
        radiance = unpackRgb9e5(nodeRadiance[node]);
        if (mode == kDebugModeSolid) {
            float shade = kFaceShade[v / 6];
            albedo *= shade;
            normal = (normal * 0.5 + 0.5) * shade * 2.0 - 1.0;
        }
    }
    vColor = uColor == kDebugColorAlbedo   ? albedo
             : uColor == kDebugColorNormal ? normal * 0.5 + 0.5
             : uColor == kDebugColorLevel  ? levelColor(level)
                                           : radiance;
}
