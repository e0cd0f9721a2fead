// Voxelization: world-space vertices to the octree cube's leaf-voxel coordinates (0 .. resolution).
#define SVOGI_NO_CHILD
#include "octree.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 3) in vec2 inUv;
layout(location = 4) in uint inMaterial;

layout(location = 0) out vec3 vGrid;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec2 vUv;
layout(location = 3) flat out uint vMaterial;

void main() {
    vGrid = (inPosition - octree.origin) / octree.side * float(octree.resolution);
    vNormal = inNormal;
    vUv = inUv;
    vMaterial = inMaterial;
}
