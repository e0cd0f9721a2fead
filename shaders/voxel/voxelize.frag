// Voxelization (raster path): the voxels of this pixel's column that the triangle touches become voxel
// fragments, appended to the fragment list through an atomic counter. Conservative mode tests each candidate
// voxel of the column exactly against the triangle and records how much of the voxel the triangle covers;
// thin mode takes the one voxel at the pixel centre's depth.
#define SVOGI_NO_CHILD
#include "octree.glsl"
#include "../common/material.glsl"

layout(std430, binding = kSsboFragments) writeonly buffer FragmentBlock { VoxelFragment fragments[]; };
layout(std430, binding = kSsboCounters) coherent buffer CounterBlock { BuildCounters counters; };
#include "voxelize_column.glsl"

layout(location = 0) in vec3 gNormal;
layout(location = 1) in vec2 gUv;
layout(location = 2) flat in uint gMaterial;
layout(location = 3) flat in uint gAxis;
layout(location = 4) flat in vec3 gTri0;
layout(location = 5) flat in vec3 gTri1;
layout(location = 6) flat in vec3 gTri2;
layout(location = 7) flat in vec4 gBox;

void main() {
    // Derivatives first, while every invocation of the quad is still running.
    vec2 uvDx = dFdx(gUv), uvDy = dFdy(gUv);
    vec2 pixel = floor(gl_FragCoord.xy);
    if (pixel.x + 1.0 < gBox.x || pixel.y + 1.0 < gBox.y || pixel.x > gBox.z || pixel.y > gBox.w) return;
    voxelizeColumn(setupTriangleBoxTest(gTri0, gTri1, gTri2, kVoxelSlack), gTri0, gTri1, gTri2, gAxis, pixel, materials[gMaterial], gNormal, gUv, uvDx, uvDy);
}
