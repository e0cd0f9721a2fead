// The near-layer bits of an interior node's opacity word (shared/interop.h, kNearLayerShift), as the CPU twin
// of the mipmap sets them: per face, whether the layer of children that a ray travelling that way meets first
// holds most of the node's opacity along the axis. The tracer's entry-side test reads them.
#include <gtest/gtest.h>

#include "cpu/Voxelizer.h"

using namespace svogi;

namespace {
// A wall of leaves facing -x at leaf column x, filling y and z of a 4^3 tree.
std::vector<gpu::VoxelFragment> wallAt(std::uint32_t x) {
    std::vector<gpu::VoxelFragment> out;
    const std::uint32_t minusX = 0x81u;  // -127 as a signed byte: the normal (-1, 0, 0)
    for (std::uint32_t y = 0; y < 4; ++y)
        for (std::uint32_t z = 0; z < 4; ++z)
            out.push_back({gpu::fragmentPosWord(glm::uvec3(x, y, z)), 0xFF808080u, minusX, 0u});
    return out;
}
std::uint32_t nearBits(const octree::OctreeSnapshot& s, int level, glm::uvec3 p) {
    const auto& v = s.nodes[static_cast<std::size_t>(level)].at(octree::OctreeSnapshot::key(p));
    EXPECT_TRUE(v.interior);
    return (v.opacityXYZ >> gpu::kNearLayerShift) & gpu::kNearLayerMask;
}
constexpr std::uint32_t kPlusX = 1u << 0, kMinusX = 1u << 1;
}  // namespace

TEST(NearLayer, AWallInTheFarHalfIsNearOnlyForRaysFromBeyondIt) {
    // Leaf x = 1: the far half of node (0, 0, 0) of level 1 for a ray travelling +x, the near half for -x.
    const auto s = cpu::referenceOctree(wallAt(1), 2, 1.0f);
    EXPECT_EQ(nearBits(s, 1, {0, 0, 0}), kMinusX);
    EXPECT_EQ(nearBits(s, 1, {0, 1, 1}), kMinusX);
    // The axes it is seen edge-on from hold (almost) no opacity: no bit.
    EXPECT_EQ(nearBits(s, 1, {0, 0, 0}) & ~(kPlusX | kMinusX), 0u);
}

TEST(NearLayer, AWallInTheNearHalfIsNearForRaysEnteringThere) {
    // Leaf x = 2: the near half of node (1, 0, 0) of level 1 for +x. The root sees it in its far half for
    // +x (children x = 1), its near half for -x; along y and z its children's (edge-on) opacity is the same
    // in both halves, so both faces count it as near.
    const auto s = cpu::referenceOctree(wallAt(2), 2, 1.0f);
    EXPECT_EQ(nearBits(s, 1, {1, 0, 0}), kPlusX);
    EXPECT_EQ(nearBits(s, 0, {0, 0, 0}) & (kPlusX | kMinusX), kMinusX);
}
