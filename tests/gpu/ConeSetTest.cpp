// The diffuse cone set (GiPass::coneSet): cosine-weighted shares that sum to pi, axes in the hemisphere, and
// many narrow cones spread over it rather than left in one ring.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gi/GiPass.h"

using namespace svogi;

namespace {
constexpr float kPi = 3.14159265f;

float angleDeg(const glm::vec3& a, const glm::vec3& b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}
}  // namespace

TEST(ConeSet, SharesSumToPiAndAxesPointUp) {
    for (int count = 1; count <= static_cast<int>(gpu::kMaxCones); ++count) {
        glm::vec4 cones[gpu::kMaxCones];
        gi::GiPass::coneSet(count, glm::radians(60.0f), cones);
        float sum = 0.0f;
        for (int i = 0; i < count; ++i) {
            EXPECT_NEAR(glm::length(glm::vec3(cones[i])), 1.0f, 1e-5f) << count << " cones, cone " << i;
            EXPECT_GT(cones[i].z, 0.1f) << count << " cones, cone " << i;
            EXPECT_GT(cones[i].w, 0.0f);
            sum += cones[i].w;
        }
        EXPECT_NEAR(sum, kPi, 1e-4f) << count << " cones";
    }
}

TEST(ConeSet, ManyNarrowConesCoverTheHemisphere) {
    // Every direction up to 75 degrees from the normal lies within 1.35 half-apertures of some cone's axis
    // (one ring of 15 cones of 40 degrees leaves 28.6 degrees near the horizon).
    for (const auto& [count, apertureDeg] : {std::pair{12, 45.0f}, {16, 40.0f}}) {
        glm::vec4 cones[gpu::kMaxCones];
        gi::GiPass::coneSet(count, glm::radians(apertureDeg), cones);
        float worst = 0.0f;
        for (float polar = 0.0f; polar <= 75.0f; polar += 2.5f)
            for (float phi = 0.0f; phi < 360.0f; phi += 5.0f) {
                const float t = glm::radians(polar), p = glm::radians(phi);
                const glm::vec3 d(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
                float nearest = 180.0f;
                for (int i = 0; i < count; ++i) nearest = std::min(nearest, angleDeg(d, glm::vec3(cones[i])));
                worst = std::max(worst, nearest);
            }
        EXPECT_LE(worst, 1.35f * 0.5f * apertureDeg) << count << " cones of " << apertureDeg << " degrees";
    }
}

TEST(ConeSet, RingsAreTheConesOfOnePolarAngle) {
    // coneRingOf names the rings as coneSet lays them: one polar angle each, growing from the centre out.
    for (int count = 1; count <= static_cast<int>(gpu::kMaxCones); ++count) {
        glm::vec4 cones[gpu::kMaxCones];
        gi::GiPass::coneSet(count, glm::radians(45.0f), cones);
        const int rings = gi::GiPass::coneRings(count);
        std::vector<float> polar(static_cast<size_t>(rings), -1.0f);
        int distinct = 0;
        for (int i = 0; i < count; ++i) {
            const int r = gi::GiPass::coneRingOf(count, i);
            ASSERT_GE(r, 0);
            ASSERT_LT(r, rings) << count << " cones, cone " << i;
            if (i > 0) {
                EXPECT_GE(r, gi::GiPass::coneRingOf(count, i - 1)) << count << " cones, cone " << i;
            }
            if (i == 0 || std::abs(cones[i].z - cones[i - 1].z) > 1e-5f) ++distinct;
            if (polar[static_cast<size_t>(r)] < 0.0f) polar[static_cast<size_t>(r)] = cones[i].z;
            EXPECT_NEAR(cones[i].z, polar[static_cast<size_t>(r)], 1e-5f) << count << " cones, cone " << i;
        }
        EXPECT_EQ(distinct, rings) << count << " cones";
    }
}
