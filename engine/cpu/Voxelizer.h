#pragma once
// CPU references for the octree: the exact set of voxels each triangle touches (triangle/box overlap, the
// separating-axis test that shaders/voxel/tribox.glsl sets up per triangle, here in double precision) and the
// octree that the GPU build must produce from a given fragment list (the same integer rules for leaf means
// and mipmaps).
#include <glm/glm.hpp>

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "scene/Scene.h"
#include "shared/interop.h"
#include "octree/Octree.h"

namespace svogi::cpu {

bool triangleOverlapsBox(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                         const glm::dvec3& centre, const glm::dvec3& halfSize);

// Keys as octree::OctreeSnapshot::key. Alpha-masked triangles are included unless skipMasked. The voxel's
// half-size is 0.5 leaf voxels; tests move it by a hair to tell a voxel a triangle only touches on its face.
std::unordered_set<std::uint64_t> exactVoxels(const scene::Scene& scene, const octree::Grid& grid,
                                              bool skipMasked = false, double halfSize = 0.5);

// A leaf's opacity along x, y and z (0..255) from its opacity and its packed snorm4x8 normal (xyz, stored
// agreement in w: gpu::storedLeafAgreement): shaders/voxel/octree.glsl leafAxisOpacity, bit for bit.
glm::uvec3 leafAxisOpacity(std::uint32_t opacity, std::uint32_t packedNormal);

// The tree the build makes from `fragments` (leaf means, opacity, mipmapped interior nodes), with the blended
// or the planar leaf model (gpu::kLeafModelPlanar).
octree::OctreeSnapshot referenceOctree(const std::vector<gpu::VoxelFragment>& fragments, int levels,
                                       float maxEmission, bool planarLeaves = false);

}  // namespace svogi::cpu
