// The scene's animated vertices at this frame's pose (res::ScenePose), as scene::poseScene computes them on
// the CPU: morph targets first, then the node's world transform or, for a skinned vertex, the sum over its
// 4 influences of weight x joint matrix; normals by the cofactor matrix (defined for a zero scale), tangents
// by the linear part, handedness flipped by a mirroring transform. Only position, normal and tangent are
// written; the UVs and material stay as loaded.
#include "../shared/interop.h"

layout(std430, binding = kSsboSceneVertices) buffer VertexBlock { uint vertexWords[]; };
layout(std430, binding = kSsboPoseLocal) readonly buffer LocalBlock { uint localWords[]; };
layout(std430, binding = kSsboPoseVertexMesh) readonly buffer VertexMeshBlock { uint vertexMesh[]; };
layout(std430, binding = kSsboPoseMeshes) readonly buffer MeshBlock { PoseMesh meshes[]; };
layout(std430, binding = kSsboPoseMorph) readonly buffer MorphBlock { vec4 morphDeltas[]; };
layout(std430, binding = kSsboPoseSkin) readonly buffer SkinBlock { PoseSkinVertex skinVertices[]; };
layout(std430, binding = kSsboPoseMatrices) readonly buffer MatrixBlock { mat4 matrices[]; };
layout(std430, binding = kSsboPoseWeights) readonly buffer WeightBlock { float weights[]; };
layout(location = kLocPoseVertexCount) uniform uint uVertexCount;

layout(local_size_x = 64) in;

vec3 localVec3(uint base) {
    return uintBitsToFloat(uvec3(localWords[base], localWords[base + 1u], localWords[base + 2u]));
}

void writeVec(uint base, vec4 v, uint n) {
    vertexWords[base] = floatBitsToUint(v.x);
    vertexWords[base + 1u] = floatBitsToUint(v.y);
    vertexWords[base + 2u] = floatBitsToUint(v.z);
    if (n == 4u) vertexWords[base + 3u] = floatBitsToUint(v.w);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uVertexCount) return;
    PoseMesh m = meshes[vertexMesh[i]];
    uint k = i - m.localFirst;
    uint src = i * kVertexWords;
    vec3 p = localVec3(src + kVertexPositionWord);
    vec3 n = localVec3(src + kVertexNormalWord);
    vec4 t = vec4(localVec3(src + kVertexTangentWord), uintBitsToFloat(localWords[src + kVertexTangentWord + 3u]));
    for (uint j = 0u; j < m.morphTargets; ++j) {
        float w = weights[m.weightFirst + j];
        uint d = 2u * (m.morphFirst + j * m.count + k);
        p += w * morphDeltas[d].xyz;
        n += w * morphDeltas[d + 1u].xyz;
    }
    mat4 world = matrices[m.matrix];
    if (m.skinned != 0u) {
        PoseSkinVertex s = skinVertices[m.skinFirst + k];
        world = mat4(0.0);
        // Unrolled: llvmpipe gives an invocation's loops one iteration budget (docs/platform.md).
        if (s.weights.x != 0.0) world += s.weights.x * matrices[m.matrix + s.joints.x];
        if (s.weights.y != 0.0) world += s.weights.y * matrices[m.matrix + s.joints.y];
        if (s.weights.z != 0.0) world += s.weights.z * matrices[m.matrix + s.joints.z];
        if (s.weights.w != 0.0) world += s.weights.w * matrices[m.matrix + s.joints.w];
    }
    mat3 linear = mat3(world);
    float det = determinant(linear);
    float flip = det < 0.0 ? -1.0 : 1.0;
    mat3 cofactor = mat3(cross(linear[1], linear[2]), cross(linear[2], linear[0]), cross(linear[0], linear[1]));
    vec3 nn = cofactor * flip * n;
    vec3 tt = linear * t.xyz;
    uint dst = (m.first + k) * kVertexWords;
    writeVec(dst + kVertexPositionWord, world * vec4(p, 1.0), 3u);
    writeVec(dst + kVertexNormalWord, vec4(length(nn) > 0.0 ? normalize(nn) : n, 0.0), 3u);
    writeVec(dst + kVertexTangentWord, vec4(length(tt) > 0.0 ? normalize(tt) : t.xyz, t.w * flip), 4u);
}
