// The leaves' directional opacity that the mipmap starts from (cpu::leafAxisOpacity, the twin of the
// shader's): a surface blocks the axes it faces and not those it is seen edge-on from, which is what keeps a
// lit floor outside a wall from showing through it in coarse nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "cpu/Voxelizer.h"

using namespace svogi;

namespace {
std::uint32_t packNormal(glm::vec3 n, float agreement) {
    n = glm::normalize(n);
    std::uint32_t out = 0;
    const float v[4] = {n.x, n.y, n.z, agreement};
    for (int i = 0; i < 4; ++i)
        out |= (static_cast<std::uint32_t>(static_cast<int>(std::lround(v[i] * 127.0f))) & 0xFFu) << (8 * i);
    return out;
}
}  // namespace

TEST(LeafAxisOpacity, AFloorBlocksOnlyVerticalRays) {
    EXPECT_EQ(cpu::leafAxisOpacity(255, packNormal({0, 1, 0}, 1.0f)), glm::uvec3(0, 255, 0));
    EXPECT_EQ(cpu::leafAxisOpacity(255, packNormal({0, -1, 0}, 1.0f)), glm::uvec3(0, 255, 0));
}

TEST(LeafAxisOpacity, ATiltedSurfaceBlocksByItsSlope) {
    const glm::uvec3 o = cpu::leafAxisOpacity(255, packNormal({0, 1, 1}, 1.0f));
    EXPECT_EQ(o, glm::uvec3(0, 255, 255));
    const glm::uvec3 steep = cpu::leafAxisOpacity(255, packNormal({std::tan(0.3f), 1, 0}, 1.0f));
    EXPECT_EQ(steep.y, 255u);
    EXPECT_NEAR(static_cast<double>(steep.x), 255.0 * std::tan(0.3), 2.0);
    EXPECT_EQ(steep.z, 0u);
}

TEST(LeafAxisOpacity, DisagreeingNormalsAreIsotropic) {
    EXPECT_EQ(cpu::leafAxisOpacity(200, packNormal({0, 1, 0}, 0.0f)), glm::uvec3(200));
    EXPECT_EQ(cpu::leafAxisOpacity(200, 0u), glm::uvec3(200));  // no normal at all
    const glm::uvec3 half = cpu::leafAxisOpacity(255, packNormal({0, 1, 0}, 0.5f));
    EXPECT_EQ(half.y, 255u);
    EXPECT_NEAR(static_cast<double>(half.x), 127.5, 1.5);
}

// The planar leaf model: two faces at right angles in one voxel (a box's edge) have a mean normal 0.71 long.
// They are two planes, not a rough surface, so a ray along the edge passes; blended, such a voxel blocks (and
// shows its sunlit outside) from every direction. Only where the normals nearly cancel, below
// kPlanarAgreement, does the blend remain (agreement 0.125 keeps 7/8 of isotropic), and on emitters, whose
// faces all emit.
TEST(LeafAxisOpacity, PlanarLeavesSeeABoxEdgeAsPlanes) {
    const auto stored = [](float agreement, bool emits) {
        return gpu::storedLeafAgreement(agreement, gpu::kLeafModelPlanar, emits);
    };
    EXPECT_EQ(cpu::leafAxisOpacity(255, packNormal({-1, 1, 0}, stored(0.71f, false))),
              glm::uvec3(255, 255, 0));
    EXPECT_EQ(cpu::leafAxisOpacity(255, packNormal({0, 1, 0}, stored(0.5f, false))), glm::uvec3(0, 255, 0));
    const glm::uvec3 blended = cpu::leafAxisOpacity(255, packNormal({-1, 1, 0}, 0.71f));
    EXPECT_GT(blended.z, 60u);  // blended: the edge blocks along itself
    EXPECT_EQ(gpu::storedLeafAgreement(0.71f, gpu::kLeafModelBlended, false), 0.71f);
    EXPECT_EQ(cpu::leafAxisOpacity(255, packNormal({-1, 1, 0}, stored(0.71f, true))),
              blended);  // an emitter's
    const glm::uvec3 sheet = cpu::leafAxisOpacity(255, packNormal({0, 1, 0}, stored(0.125f, false)));
    EXPECT_EQ(sheet.y, 255u);
    EXPECT_NEAR(static_cast<double>(sheet.x), 255.0 * 0.875, 1.5);
}

TEST(LeafAxisOpacity, ScalesWithCoverage) {
    EXPECT_EQ(cpu::leafAxisOpacity(128, packNormal({1, 0, 0}, 1.0f)), glm::uvec3(128, 0, 0));
    EXPECT_EQ(cpu::leafAxisOpacity(0, packNormal({1, 0, 0}, 1.0f)), glm::uvec3(0));
}
