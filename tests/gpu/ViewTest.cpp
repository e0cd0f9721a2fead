// The view table: every view parses from its name and back; levels only where a view takes one.
#include <gtest/gtest.h>

#include "frame/View.h"

using namespace svogi;

TEST(Views, EveryNameParsesAndPrintsBack) {
    for (const auto& info : frame::kViews) {
        const auto v = frame::parseView(info.name);
        ASSERT_TRUE(v) << info.name;
        EXPECT_EQ(v->kind, info.kind);
        EXPECT_EQ(frame::viewName(*v), info.name);
        EXPECT_EQ(&v->info(), &info);
    }
    EXPECT_EQ(frame::viewNames().size(), frame::kViews.size());
}

TEST(Views, LevelsAreCheckedAgainstTheOctreesLevels) {
    const auto top = frame::parseView("voxels:" + std::to_string(gpu::kMaxLevels - 1));
    ASSERT_TRUE(top);
    EXPECT_EQ(top->voxelLevel, static_cast<int>(gpu::kMaxLevels) - 1);
    EXPECT_EQ(frame::viewName(*top), "voxels:" + std::to_string(gpu::kMaxLevels - 1));
    for (const char* bad :
         {"voxels:12", "voxels:", "voxels:-1", "voxels:1x", "final:3", "voxel", "bogus", ""})
        EXPECT_FALSE(frame::parseView(bad)) << bad;
}

TEST(Views, OnlyTheOctreeViewsAreOverlaysAndOnlyRadianceIsToneMapped) {
    for (const auto& info : frame::kViews) {
        const bool octree = info.kind == frame::ViewKind::Voxels || info.kind == frame::ViewKind::Fragments;
        EXPECT_EQ(info.overlay, octree) << info.name;
        const bool radiance =
            info.kind == frame::ViewKind::Final || info.kind == frame::ViewKind::DirectDiffuse ||
            info.kind == frame::ViewKind::IndirectDiffuse || info.kind == frame::ViewKind::IndirectSpecular;
        EXPECT_EQ(info.toneMapped, radiance) << info.name;
    }
}
