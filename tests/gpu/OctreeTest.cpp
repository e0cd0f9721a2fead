// The GPU octree against the CPU references: the compute voxelizer makes the exact triangle/box set (up to
// voxels a triangle only touches on a face, within float rounding), the raster one contains it; the tree
// built from a fragment list equals the CPU tree from the same list; rebuilds are identical; buffers forced
// far too small give the same tree; alpha-masked foliage is cut out.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "cpu/Voxelizer.h"
#include "support/GltfWriter.h"
#include "support/GpuTest.h"
#include "voxel/OctreeBuilder.h"

using namespace svogi;

namespace {

const std::filesystem::path kAssets = std::filesystem::path(SVOGI_SOURCE_DIR) / "assets";

struct OctreeRig {
    gl::ProgramRegistry programs;
    platform::Profiler profiler{false};
    res::SceneGpu gpu;
    voxel::OctreeBuilder builder;
    explicit OctreeRig(const scene::Scene& s, int levels, voxel::Voxelizer v = voxel::Voxelizer::Auto)
        : gpu(s, {256, 1.0f}), builder(programs, s) {
        builder.settings.levels = levels;
        builder.settings.voxelizer = v;
    }
    void build() {
        profiler.beginFrame();
        builder.build(gpu, profiler);
        profiler.endFrame();
    }
};

std::unordered_set<std::uint64_t> voxelSet(const std::vector<gpu::VoxelFragment>& f) {
    std::unordered_set<std::uint64_t> s;
    for (const auto& v : f) s.insert(octree::OctreeSnapshot::key(gpu::fragmentPosition(v)));
    return s;
}

bool touchesAny(std::uint64_t key, const std::unordered_set<std::uint64_t>& set) {
    const glm::ivec3 p(octree::OctreeSnapshot::position(key));
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec3 q = p + glm::ivec3(dx, dy, dz);
                if (glm::any(glm::lessThan(q, glm::ivec3(0)))) continue;
                if (set.count(octree::OctreeSnapshot::key(glm::uvec3(q)))) return true;
            }
    return false;
}

// Raster voxels contain the exact set; extra voxels each touch an exact one.
void expectConservative(const scene::Scene& s, int levels, const std::string& what) {
    OctreeRig rig(s, levels, voxel::Voxelizer::Raster);
    rig.builder.settings.alphaTest = false;  // the exact reference has no textures
    rig.build();
    ASSERT_EQ(rig.builder.stats().batches, 1);
    const auto gpuSet = voxelSet(rig.builder.readFragments());
    const auto exact = cpu::exactVoxels(s, rig.builder.grid());
    std::size_t missed = 0, extra = 0, farExtra = 0;
    for (auto k : exact) missed += gpuSet.count(k) == 0;
    for (auto k : gpuSet)
        if (!exact.count(k)) {
            ++extra;
            farExtra += !touchesAny(k, exact);
        }
    std::printf("%s at %d^3: exact %zu voxels, gpu %zu, missed %zu, extra %zu (not touching: %zu)\n",
                what.c_str(), 1 << levels, exact.size(), gpuSet.size(), missed, extra, farExtra);
    EXPECT_GT(exact.size(), 0u);
    EXPECT_EQ(missed, 0u) << what;
    EXPECT_EQ(farExtra, 0u) << what;
}

// Compute voxels are the exact set: every voxel the triangle overlaps by more than a hair (kFace leaf voxels)
// is there, and none it misses by more than a hair. Voxels within the hair, which a triangle only touches on
// a face, are counted: float rounding of the vertices and the overlap test's slack decide those.
constexpr double kFace = 3e-4;
struct ExactCount {
    std::size_t exact = 0, faceOnly = 0;
};
ExactCount expectExact(const scene::Scene& s, int levels, const std::string& what) {
    OctreeRig rig(s, levels, voxel::Voxelizer::Compute);
    rig.builder.settings.alphaTest = false;  // the exact reference has no textures
    rig.build();
    EXPECT_EQ(rig.builder.stats().batches, 1);
    EXPECT_STREQ(rig.builder.stats().voxelizer, "compute");
    const auto gpuSet = voxelSet(rig.builder.readFragments());
    const auto exact = cpu::exactVoxels(s, rig.builder.grid());
    const auto inner = cpu::exactVoxels(s, rig.builder.grid(), false, 0.5 - kFace);
    const auto outer = cpu::exactVoxels(s, rig.builder.grid(), false, 0.5 + kFace);
    std::size_t missed = 0, extra = 0, faceMissed = 0, faceExtra = 0;
    for (auto k : exact)
        if (!gpuSet.count(k)) (inner.count(k) ? missed : faceMissed) += 1;
    for (auto k : gpuSet)
        if (!exact.count(k)) (outer.count(k) ? faceExtra : extra) += 1;
    std::printf(
        "%s at %d^3 (compute): exact %zu voxels, gpu %zu; missed %zu, extra %zu; face-only: %zu "
        "missed, %zu extra\n",
        what.c_str(), 1 << levels, exact.size(), gpuSet.size(), missed, extra, faceMissed, faceExtra);
    EXPECT_GT(exact.size(), 0u);
    EXPECT_EQ(missed, 0u) << what;
    EXPECT_EQ(extra, 0u) << what;
    return {exact.size(), faceMissed + faceExtra};
}

scene::Scene singleTriangle(const std::string& name, glm::vec3 a, glm::vec3 b, glm::vec3 c,
                            glm::vec3 boundsMin, glm::vec3 boundsMax) {
    test::GltfWriter w;
    const int m = w.addMaterial({});
    w.addTriangles({a, b, c}, {{0, 0}, {1, 0}, {0, 1}}, m);
    // Two tiny triangles at opposite corners fix the grid cube, whatever the triangle under test.
    w.addTriangles({boundsMin, boundsMin + glm::vec3(1e-3f, 0, 0), boundsMin + glm::vec3(0, 1e-3f, 0)}, {},
                   m);
    w.addTriangles({boundsMax, boundsMax - glm::vec3(1e-3f, 0, 0), boundsMax - glm::vec3(0, 1e-3f, 0)}, {},
                   m);
    return scene::loadScene(w.write(test::testOutputDir("octree"), name));
}

constexpr int kOpacitySlack = 4;

void expectSameTree(const octree::OctreeSnapshot& a, const octree::OctreeSnapshot& b, const std::string& what,
                    bool exactNormals = true) {
    ASSERT_EQ(a.levels, b.levels);
    EXPECT_EQ(a.nodesPerLevel, b.nodesPerLevel) << what;
    for (int k = 0; k <= a.levels; ++k) {
        const auto& la = a.nodes[static_cast<std::size_t>(k)];
        const auto& lb = b.nodes[static_cast<std::size_t>(k)];
        ASSERT_EQ(la.size(), lb.size()) << what << " level " << k;
        std::size_t differ = 0, nearDiffer = 0, interior = 0;
        int worstOpacity = 0;
        for (const auto& [key, va] : la) {
            auto it = lb.find(key);
            if (it == lb.end()) {
                ++differ;
                continue;
            }
            const auto& vb = it->second;
            bool same = va.interior == vb.interior;
            if (exactNormals) {
                same = same && (va.albedo & 0xFFFFFFu) == (vb.albedo & 0xFFFFFFu);
                same = same && va.normal == vb.normal && va.emission == vb.emission &&
                       va.opacityXYZ == vb.opacityXYZ && va.opacity == vb.opacity && va.albedo == vb.albedo;
            } else {  // within one step of rounding per byte (GLSL leaves round-half direction open)
                // The leaves' directional opacity follows their normals: a step in a small normal component
                // moves the opacity of the axis it faces edge-on by a few units, and the mean opacity (also
                // albedo's top byte) with it.
                const int isoDiff = std::abs(int(va.opacity) - int(vb.opacity));
                worstOpacity = std::max(worstOpacity, isoDiff);
                same = same && isoDiff <= kOpacitySlack &&
                       std::abs(int(va.albedo >> 24) - int(vb.albedo >> 24)) <= kOpacitySlack;
                // An interior node's albedo is its children's mean weighted by their opacity, which (a leaf's
                // coverage: gpu::leafCoverage) goes through a float division: a step there moves a byte by
                // one.
                for (int c = 0; c < 3; ++c)
                    same = same && std::abs(int((va.albedo >> (8 * c)) & 0xFF) -
                                            int((vb.albedo >> (8 * c)) & 0xFF)) <= (va.interior ? 1 : 0);
                for (int c = 0; c < 3; ++c) {
                    const int d = std::abs(int((va.opacityXYZ >> (8 * c)) & 0xFF) -
                                           int((vb.opacityXYZ >> (8 * c)) & 0xFF));
                    worstOpacity = std::max(worstOpacity, d);
                    same = same && d <= kOpacitySlack;
                }
                for (int c = 0; c < 4; ++c)
                    same = same && std::abs(int(std::int8_t(va.normal >> (8 * c))) -
                                            int(std::int8_t(vb.normal >> (8 * c)))) <= 1;
                same = same && (va.emission >> 27) == (vb.emission >> 27)
                           ? same && std::abs(int(va.emission & 511) - int(vb.emission & 511)) <= 1
                           : same;
                // The near-layer bits compare sums of those opacities with a threshold: a step of rounding
                // may flip one, so they are counted apart.
                interior += va.interior;
                nearDiffer +=
                    (va.opacityXYZ >> gpu::kNearLayerShift) != (vb.opacityXYZ >> gpu::kNearLayerShift);
            }
            differ += !same;
        }
        EXPECT_EQ(differ, 0u) << what << ": " << differ << " nodes differ at level " << k
                              << " (largest directional opacity difference " << worstOpacity << ")";
        EXPECT_LE(nearDiffer, interior / 100) << what << ": " << nearDiffer << " of " << interior
                                              << " interior nodes' near-layer bits differ at level " << k;
        if (nearDiffer > 0 && nearDiffer <= interior / 100)
            std::printf("%s: near-layer bits of %zu of %zu interior nodes differ at level %d\n", what.c_str(),
                        nearDiffer, interior, k);
    }
}

}  // namespace

class Octree : public test::GpuTest {};

TEST_F(Octree, ConservativeVoxelizationOfSpecialTriangles) {
    const glm::vec3 lo(-1.0f), hi(1.0f);
    expectConservative(singleTriangle("axis-aligned", {-0.7f, 0.1f, -0.6f}, {0.6f, 0.1f, -0.6f},
                                      {-0.7f, 0.1f, 0.5f}, lo, hi),
                       6, "axis-aligned triangle");
    expectConservative(singleTriangle("sliver", {-0.9f, -0.8f, 0.1f}, {0.85f, 0.7f, 0.13f},
                                      {0.851f, 0.702f, 0.125f}, lo, hi),
                       6, "sliver");
    expectConservative(singleTriangle("sub-voxel", {0.101f, 0.202f, 0.303f}, {0.104f, 0.203f, 0.304f},
                                      {0.102f, 0.206f, 0.305f}, lo, hi),
                       6, "sub-voxel triangle");
    expectConservative(singleTriangle("diagonal", {-0.95f, -0.9f, -0.85f}, {0.9f, -0.7f, 0.95f},
                                      {-0.3f, 0.95f, 0.2f}, lo, hi),
                       6, "large diagonal triangle");
    expectConservative(
        singleTriangle("huge", {-1.0f, -1.0f, 0.99f}, {1.0f, -1.0f, -1.0f}, {0.0f, 1.0f, 0.0f}, lo, hi), 5,
        "very large triangle");
}

TEST_F(Octree, ComputeVoxelizationOfSpecialTriangles) {
    const glm::vec3 lo(-1.0f), hi(1.0f);
    expectExact(singleTriangle("axis-aligned", {-0.7f, 0.1f, -0.6f}, {0.6f, 0.1f, -0.6f}, {-0.7f, 0.1f, 0.5f},
                               lo, hi),
                6, "axis-aligned triangle");
    // On a voxel face exactly (x = 0 is the middle of the 64^3 grid): both voxels of each column.
    expectExact(
        singleTriangle("on-a-face", {0.0f, -0.7f, -0.6f}, {0.0f, 0.6f, -0.6f}, {0.0f, -0.7f, 0.5f}, lo, hi),
        6, "triangle on a voxel face");
    expectExact(singleTriangle("sliver", {-0.9f, -0.8f, 0.1f}, {0.85f, 0.7f, 0.13f}, {0.851f, 0.702f, 0.125f},
                               lo, hi),
                6, "sliver");
    expectExact(singleTriangle("sub-voxel", {0.101f, 0.202f, 0.303f}, {0.104f, 0.203f, 0.304f},
                               {0.102f, 0.206f, 0.305f}, lo, hi),
                6, "sub-voxel triangle");
    expectExact(singleTriangle("diagonal", {-0.95f, -0.9f, -0.85f}, {0.9f, -0.7f, 0.95f},
                               {-0.3f, 0.95f, 0.2f}, lo, hi),
                6, "large diagonal triangle");
    // More than kVoxelizeMaxTiles tiles of the smallest side at 1024^3: cut into wider tiles. (Nearly flat,
    // so that the CPU reference's walk of its bounding box stays short.)
    expectExact(
        singleTriangle("huge", {-1.0f, -1.0f, 0.01f}, {1.0f, -1.0f, 0.02f}, {-1.0f, 1.0f, 0.0f}, lo, hi), 10,
        "very large triangle");
    // At 2048^3, past 1024 on every axis: a fragment's z keeps its eleventh bit in the normal's top byte.
    expectExact(singleTriangle("far-corner", {0.93f, 0.94f, 0.95f}, {0.96f, 0.94f, 0.97f},
                               {0.94f, 0.97f, 0.99f}, lo, hi),
                11, "small triangle in the far corner");
}

TEST_F(Octree, ComputeVoxelizationOfTheScenes) {
    for (const char* name : {"cornell-sun", "cornell-emissive", "sealed-room"})
        expectExact(scene::loadScene(kAssets / "scenes" / (std::string(name) + ".gltf")), 7, name);
    const scene::Scene sponza = test::sponza();
    for (int levels : {6, 7}) {
        const ExactCount c = expectExact(sponza, levels, "sponza");
        EXPECT_LT(c.faceOnly, c.exact / 1000) << "face-only voxels at " << (1 << levels) << "^3";
    }
}

TEST_F(Octree, TheVoxelizersMakeTheSameTree) {
    // Same voxels, and leaf values within rounding: the raster path interpolates in the rasterizer, the
    // compute path in the shader, and the texture gradients come from dFdx there and from the plane here.
    for (const char* name : {"cornell-sun", "cornell-emissive"}) {
        const scene::Scene s = scene::loadScene(kAssets / "scenes" / (std::string(name) + ".gltf"));
        OctreeRig raster(s, 7, voxel::Voxelizer::Raster), compute(s, 7, voxel::Voxelizer::Compute);
        raster.build();
        compute.build();
        EXPECT_EQ(raster.builder.stats().fragments, compute.builder.stats().fragments) << name;
        expectSameTree(raster.builder.readBack(), compute.builder.readBack(), name, /*exactNormals=*/false);
    }
}

TEST_F(Octree, ConservativeVoxelizationOfTheScenes) {
    for (const char* name : {"cornell-sun", "cornell-emissive", "sealed-room"})
        expectConservative(scene::loadScene(kAssets / "scenes" / (std::string(name) + ".gltf")), 6, name);
    expectConservative(test::sponza(), 6, "sponza");
}

TEST_F(Octree, FragmentCoverageIsTheTrianglesShareOfTheVoxel) {
    // A fragment's coverage (albedo alpha) is the triangle's area in the voxel's pixel times the share of its
    // depth there: a quad over whole voxels covers them fully, one starting half-way a column by half, and a
    // tilted one splits each pixel's area between the voxels of its column.
    const int levels = 3;
    const octree::Grid grid = octree::Grid::around({glm::vec3(0.0f), glm::vec3(8.0f)}, levels);
    const auto at = [&](float x, float y, float z) {
        return grid.origin + glm::vec3(x, y, z) * grid.voxelSize();
    };
    const auto coverage = [&](const std::vector<glm::vec3>& quad) {
        test::GltfWriter w;
        const int m = w.addMaterial({});
        w.addQuad(quad[0], quad[1], quad[2], quad[3], m);
        w.addTriangles({glm::vec3(0.0f), glm::vec3(1e-3f, 0, 0), glm::vec3(0, 1e-3f, 0)}, {}, m);
        w.addTriangles({glm::vec3(8.0f), glm::vec3(8.0f) - glm::vec3(1e-3f, 0, 0),
                        glm::vec3(8.0f) - glm::vec3(0, 1e-3f, 0)},
                       {}, m);
        OctreeRig rig(scene::loadScene(w.write(test::testOutputDir("octree"), "coverage")), levels);
        rig.build();
        std::map<std::uint64_t, std::uint32_t> c;  // voxel -> coverage (0..255)
        for (const auto& f : rig.builder.readFragments())
            c[octree::OctreeSnapshot::key(gpu::fragmentPosition(f))] += f.albedo >> 24;
        return c;
    };
    const auto key = [](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
        return octree::OctreeSnapshot::key({x, y, z});
    };
    const auto full = coverage({at(2, 2, 3.5f), at(6, 2, 3.5f), at(6, 6, 3.5f), at(2, 6, 3.5f)});
    for (std::uint32_t y = 2; y < 6; ++y)
        for (std::uint32_t x = 2; x < 6; ++x)
            EXPECT_NEAR(static_cast<double>(full.at(key(x, y, 3))), 255.0, 2.0) << x << "," << y;
    // Neighbours that the quad's edges merely touch are kept, with next to no coverage (the minimum, 1,
    // per triangle).
    EXPECT_LE(full.at(key(1, 3, 3)), 2u);

    const auto half = coverage({at(2.5f, 2, 3.5f), at(6, 2, 3.5f), at(6, 6, 3.5f), at(2.5f, 6, 3.5f)});
    EXPECT_NEAR(static_cast<double>(half.at(key(2, 3, 3))), 127.5, 2.0);
    EXPECT_NEAR(static_cast<double>(half.at(key(4, 3, 3))), 255.0, 2.0);

    // z = 2.5 + 0.5 (x - 2): each pixel's depth range spans a quarter voxel each way of its centre.
    const auto tilted = coverage({at(2, 2, 2.5f), at(6, 2, 4.5f), at(6, 6, 4.5f), at(2, 6, 2.5f)});
    for (std::uint32_t x = 2; x < 6; ++x) {
        std::uint32_t column = 0;
        for (std::uint32_t z = 0; z < 8; ++z) {
            auto it = tilted.find(key(x, 3, z));
            if (it != tilted.end()) column += it->second;
        }
        EXPECT_NEAR(static_cast<double>(column), 255.0, 4.0) << "column x = " << x;
    }
}

TEST_F(Octree, ThinVoxelsAreASubsetOfConservativeOnes) {
    OctreeRig rig(test::sponza(), 6);
    rig.builder.settings.alphaTest = false;
    rig.build();
    const auto conservative = voxelSet(rig.builder.readFragments());
    rig.builder.settings.mode = voxel::VoxelizationMode::Thin;
    rig.build();
    const auto thin = voxelSet(rig.builder.readFragments());
    std::size_t outside = 0;
    for (auto k : thin) outside += conservative.count(k) == 0;
    std::printf("sponza 64^3: thin %zu voxels, conservative %zu\n", thin.size(), conservative.size());
    EXPECT_EQ(outside, 0u);
    EXPECT_LT(thin.size(), conservative.size());
}

namespace {
// A scene's tree at 128^3 with planar leaves, checked against the CPU twin's planar tree (returned), with the
// fragments both were built from.
struct PlanarTrees {
    octree::OctreeSnapshot gpu, cpu;
    std::vector<gpu::VoxelFragment> fragments;
    float maxEmission = 0.0f;
};
PlanarTrees planarTreesOf(const char* file) {
    const scene::Scene s = scene::loadScene(kAssets / "scenes" / file);
    OctreeRig rig(s, 7);
    rig.builder.settings.leafModel = voxel::LeafModel::Planar;
    rig.build();
    PlanarTrees t{rig.builder.readBack(), {}, rig.builder.readFragments(), octree::maxEmission(s)};
    t.cpu = cpu::referenceOctree(t.fragments, 7, t.maxEmission, true);
    expectSameTree(t.gpu, t.cpu, std::string(file) + ", planar leaves", /*exactNormals=*/false);
    return t;
}
}  // namespace

// The planar leaf model (--leaves planar) gives the CPU reference's planar tree, and it is another tree than
// the blended one: the interior nodes' axis opacities differ where a box's edges and corners are.
TEST_F(Octree, PlanarLeavesTreeEqualsTheCpuPlanarTree) {
    const PlanarTrees t = planarTreesOf("cornell-sun.gltf");
    const auto& planar = t.cpu;
    const auto blended = cpu::referenceOctree(t.fragments, 7, t.maxEmission, false);
    std::size_t differ = 0, interior = 0;
    for (int k = 0; k < 7; ++k)
        for (const auto& [key, v] : planar.nodes[static_cast<std::size_t>(k)]) {
            ++interior;
            if (blended.nodes[static_cast<std::size_t>(k)].at(key).opacityXYZ != v.opacityXYZ) ++differ;
        }
    std::printf("planar leaves: %zu of %zu interior nodes' axis opacities differ from blended\n", differ,
                interior);
    EXPECT_GT(differ, interior / 20);
}

// With planar leaves an emitting leaf keeps its fragments' agreement (its faces all emit), and every other
// leaf whose normals agree at least kPlanarAgreement stores 1: the GPU's tree is the CPU's, and the ceiling
// light's edge voxels are still blended.
TEST_F(Octree, PlanarLeavesKeepTheBlendOnEmitters) {
    const PlanarTrees t = planarTreesOf("cornell-emissive.gltf");
    std::size_t blendedEmitters = 0, blendedOthers = 0;
    for (const auto& [key, v] : t.gpu.nodes[7]) {
        const auto agreement = static_cast<std::int8_t>(v.normal >> 24);
        const bool blended = agreement >= 32 && agreement < 127;  // kPlanarAgreement x 127 = 31.75
        (v.emission != 0 ? blendedEmitters : blendedOthers) += blended;
    }
    std::printf("planar leaves: %zu emitting and %zu other leaves keep the blend\n", blendedEmitters,
                blendedOthers);
    EXPECT_GT(blendedEmitters, 10u);
    EXPECT_EQ(blendedOthers, 0u);
}

TEST_F(Octree, TreeEqualsTheCpuTreeFromTheSameFragments) {
    for (const char* name : {"cornell-sun", "cornell-emissive"}) {
        const scene::Scene s = scene::loadScene(kAssets / "scenes" / (std::string(name) + ".gltf"));
        OctreeRig rig(s, 7);
        rig.build();
        const auto ref = cpu::referenceOctree(rig.builder.readFragments(), 7, octree::maxEmission(s));
        expectSameTree(rig.builder.readBack(), ref, name, /*exactNormals=*/false);
        EXPECT_EQ(rig.builder.stats().nodesPerLevel, ref.nodesPerLevel);
    }
    OctreeRig rig(test::sponza(), 7);
    rig.build();
    const auto ref = cpu::referenceOctree(rig.builder.readFragments(), 7, 1.0f);
    expectSameTree(rig.builder.readBack(), ref, "sponza", false);
    std::printf("sponza 128^3 nodes per level:");
    for (auto n : ref.nodesPerLevel) std::printf(" %llu", static_cast<unsigned long long>(n));
    std::printf("\n");
}

// The top map against the tree read back: a position holds a child tile (each its own) exactly where its node
// has children; where the node has none, its own level; elsewhere the level of the deepest node on its way.
// One tree of one batch, one of several (the tiles of later batches lie elsewhere in the pool).
void expectTopMapMatchesTree(const voxel::OctreeBuilder& builder, const char* what) {
    const octree::OctreeSnapshot s = builder.readBack();
    const std::uint32_t levels = static_cast<std::uint32_t>(s.levels);
    const std::uint32_t top = gpu::topMapLevel(levels);
    const std::vector<std::uint32_t> map = builder.readTopMap();
    ASSERT_EQ(map.size(), gpu::topMapEntries(levels)) << what;
    auto interior = [&](std::uint32_t level, glm::uvec3 p) {
        const auto it = s.nodes[level].find(octree::OctreeSnapshot::key(p));
        return it != s.nodes[level].end() && it->second.interior;
    };
    auto exists = [&](std::uint32_t level, glm::uvec3 p) {
        return level == 0 || interior(level - 1, p >> 1u);
    };
    std::unordered_set<std::uint32_t> seen;
    std::uint64_t nodes = 0, empty = 0, wrong = 0;
    for (std::uint32_t level = 0; level <= top; ++level) {
        const std::uint32_t n = 1u << level;
        for (std::uint32_t z = 0; z < n; ++z)
            for (std::uint32_t y = 0; y < n; ++y)
                for (std::uint32_t x = 0; x < n; ++x) {
                    const glm::uvec3 p(x, y, z);
                    const std::uint32_t word =
                        map[gpu::topMapOffset(level) + x + (y << level) + (z << (2 * level))];
                    if (interior(level, p)) {
                        ++nodes;
                        const bool ok = (word & gpu::kTopMapEmpty) == 0 && word != 0 &&
                                        (word & ~gpu::kTileMask) == 0 && seen.insert(word).second;
                        wrong += ok ? 0 : 1;
                        continue;
                    }
                    if (exists(level, p)) {
                        ++empty;
                        wrong += word == (gpu::kTopMapEmpty | level) ? 0 : 1;
                        continue;
                    }
                    ++empty;
                    std::uint32_t reached = level - 1;
                    while (!exists(reached, p >> (level - reached))) --reached;
                    wrong += word == (gpu::kTopMapEmpty | reached) ? 0 : 1;
                }
    }
    std::printf("%s: top map to level %u: %llu nodes, %llu empty positions\n", what, top,
                static_cast<unsigned long long>(nodes), static_cast<unsigned long long>(empty));
    EXPECT_EQ(wrong, 0u) << what;
    EXPECT_GT(nodes, 0u) << what;
    EXPECT_GT(empty, 0u) << what;
}

TEST_F(Octree, TheTopMapHoldsTheTopLevelsNodes) {
    OctreeRig rig(test::sponza(), 7);
    rig.build();
    expectTopMapMatchesTree(rig.builder, "sponza 128^3");
    const scene::Scene s = scene::loadScene(kAssets / "scenes/cornell-emissive.gltf");
    OctreeRig batched(s, 6);
    batched.builder.settings.maxFragmentCapacity = 8192;
    batched.build();
    EXPECT_GT(batched.builder.stats().batches, 1);
    expectTopMapMatchesTree(batched.builder, "cornell-emissive 64^3 in batches");
    EXPECT_NEAR(batched.builder.memory().topMap, gpu::topMapEntries(6) * 4.0 / (1 << 20), 1e-12);
}

// svogi bench --dispatch-times: each program of a build, with as many calls as the build makes (a tag, an
// allocate and a mipmap per level; the leaf sums per batch), and timing them changes nothing in the tree.
TEST_F(Octree, TheDispatchTimerSeesEveryProgramOfABuild) {
    const scene::Scene s = scene::loadScene(kAssets / "scenes/cornell-emissive.gltf");
    OctreeRig rig(s, 6, voxel::Voxelizer::Compute);
    rig.build();
    EXPECT_TRUE(rig.builder.dispatchTimer().last().empty()) << "timed while off";
    const auto untimed = rig.builder.readBack();
    rig.builder.dispatchTimer().enabled = true;
    rig.build();
    expectSameTree(untimed, rig.builder.readBack(), "a build with its dispatches timed");
    const auto& last = rig.builder.dispatchTimer().last();
    const auto calls = [&](const char* program) {
        const auto it = last.find(program);
        return it == last.end() ? 0 : it->second.calls;
    };
    EXPECT_EQ(calls("voxel/voxelize_triangles.comp"), 1);
    EXPECT_EQ(calls("voxel/tag.comp"), 6);
    EXPECT_EQ(calls("voxel/allocate.comp"), 6);
    EXPECT_EQ(calls("voxel/mipmap.comp"), 6);
    EXPECT_EQ(calls("voxel/leaf_accumulate.comp"), 1);
    EXPECT_EQ(calls("voxel/leaf_finalize.comp"), 1);
    EXPECT_EQ(calls("voxel/top_map.comp"), 1);
    for (const auto& [program, e] : last) EXPECT_GE(e.ms, 0.0) << program;
    const std::size_t programs = last.size();
    EXPECT_EQ(rig.builder.dispatchTimer().takeLast().size(), programs);
    EXPECT_TRUE(rig.builder.dispatchTimer().takeLast().empty()) << "a build's times are taken once";

    OctreeRig batched(s, 6, voxel::Voxelizer::Compute);
    batched.builder.settings.maxFragmentCapacity = 8192;
    batched.builder.dispatchTimer().enabled = true;
    batched.build();
    ASSERT_GT(batched.builder.stats().batches, 1);
    EXPECT_EQ(batched.builder.dispatchTimer().last().at("voxel/leaf_accumulate.comp").calls,
              batched.builder.stats().batches);
    // A batch that overflowed the list is split and voxelized again: at least once per batch.
    EXPECT_GE(batched.builder.dispatchTimer().last().at("voxel/voxelize_triangles.comp").calls,
              batched.builder.stats().batches);
}

TEST_F(Octree, RebuildsAreIdentical) {
    OctreeRig rig(test::sponza(), 7);
    rig.build();
    const auto first = rig.builder.readBack();
    rig.build();
    expectSameTree(first, rig.builder.readBack(), "second build");
}

TEST_F(Octree, TinyBuffersGiveTheSameTree) {
    const scene::Scene s = scene::loadScene(kAssets / "scenes/cornell-emissive.gltf");
    OctreeRig large(s, 6);
    large.build();
    const auto expected = large.builder.readBack();
    OctreeRig tiny(s, 6, voxel::Voxelizer::Compute);
    tiny.builder.settings.initialWorkCapacity = 4;  // the walls need hundreds of work tiles
    tiny.builder.settings.initialFragmentCapacity = 64;
    tiny.builder.settings.initialNodeCapacity = 64;
    tiny.builder.settings.maxFragmentCapacity = 8192;  // far below the scene's ~43k fragments: forces batches
    tiny.build();
    const auto& st = tiny.builder.stats();
    std::printf("tiny buffers: %d batches, %d fragment grows, %d node grows, %d splits\n", st.batches,
                st.fragmentGrows, st.nodeGrows, st.batchSplits);
    EXPECT_GT(st.batches, 1);
    EXPECT_GT(st.nodeGrows, 0);
    EXPECT_GT(st.fragmentGrows, 0);
    EXPECT_GT(st.workGrows, 0);
    EXPECT_EQ(st.fragments, large.builder.stats().fragments);
    expectSameTree(expected, tiny.builder.readBack(), "tiny buffers");
}

TEST_F(Octree, AlphaTestCutsFoliage) {
    OctreeRig rig(test::sponza(), 7);
    rig.builder.settings.alphaTest = false;
    rig.build();
    const auto solid = rig.builder.stats().fragments;
    rig.builder.settings.alphaTest = true;
    rig.build();
    const auto cut = rig.builder.stats().fragments;
    std::printf("sponza 128^3 fragments: %llu without alpha test, %llu with\n",
                static_cast<unsigned long long>(solid), static_cast<unsigned long long>(cut));
    EXPECT_LT(cut, solid * 97 / 100);  // the foliage planes are mostly transparent
}

TEST_F(Octree, SponzaMemoryAt256) {
    OctreeRig rig(test::sponza(), 8);
    rig.build();
    const auto m = rig.builder.memory();
    std::printf(
        "sponza 256^3: %llu fragments, %llu nodes; dense %.0f MB, full %.0f MB, fragments %.1f MB, "
        "SVO %.1f MB, working %.1f MB\n",
        static_cast<unsigned long long>(rig.builder.stats().fragments),
        static_cast<unsigned long long>(rig.builder.stats().nodes), m.denseTexture, m.fullOctree,
        m.fragmentList, m.svo, m.working);
    EXPECT_LE(m.svo, 15.0);                    // the seed's figure (docs/design-notes.md)
    EXPECT_NEAR(m.denseTexture, 128.0, 1e-9);  // 256^3 leaves x 8 B
    EXPECT_EQ(rig.builder.stats().nodesPerLevel.size(), 9u);
}

TEST_F(Octree, ASettingTheDeviceCannotHoldFallsBackToTheLastGoodBuild) {
    const scene::Scene s = scene::loadScene(kAssets / "scenes/cornell-sun.gltf");
    OctreeRig rig(s, 6);
    rig.profiler.beginFrame();
    rig.builder.update(rig.gpu, rig.profiler);
    rig.profiler.endFrame();
    const auto good = rig.builder.readBack();
    // Fragments capped far below what one triangle makes: the build cannot succeed at this size.
    rig.builder.settings.maxFragmentCapacity = 16;
    rig.builder.settings.levels = 7;
    rig.profiler.beginFrame();
    EXPECT_NO_THROW(rig.builder.update(rig.gpu, rig.profiler));
    rig.profiler.endFrame();
    EXPECT_EQ(rig.builder.settings.levels, 6);
    EXPECT_NE(rig.builder.stats().lastEvent.find("back to the last settings"), std::string::npos);
    expectSameTree(good, rig.builder.readBack(), "fallback");
    // A first build that cannot succeed is an error, not a silently different tree.
    OctreeRig fresh(s, 7);
    fresh.builder.settings.maxFragmentCapacity = 16;
    fresh.profiler.beginFrame();
    try {
        fresh.builder.update(fresh.gpu, fresh.profiler);
        ADD_FAILURE() << "a build that cannot fit did not throw";
    } catch (const std::runtime_error& e) {
        // Refused up front, from the triangles' area, before voxelizing (nothing was timed).
        EXPECT_NE(std::string(e.what()).find("triangles' area"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("use --resolution"), std::string::npos) << e.what();
    }
    fresh.profiler.endFrame();
    EXPECT_TRUE(fresh.profiler.lastFrame().empty() ||
                std::none_of(fresh.profiler.lastFrame().begin(), fresh.profiler.lastFrame().end(),
                             [](const auto& stage) { return stage.first == voxel::kStageVoxelize; }));
}

namespace {
std::uint64_t interiorNodes(const octree::OctreeSnapshot& s, int level) {
    std::uint64_t n = 0;
    for (const auto& [key, v] : s.nodes[static_cast<std::size_t>(level)]) n += v.interior ? 1 : 0;
    return n;
}
}  // namespace

// The up-front node check's occupancy is the built tree's: one level above the leaves, it counts the nodes
// that have children (leaving out alpha-tested triangles, which on Sponza changes nothing at 64^3: other
// geometry or uncut texels occupy the same voxels), so its bound is below the nodes the tree has.
TEST_F(Octree, TheNodeCheckBoundsTheTreeFromBelow) {
    struct Case {
        scene::Scene scene;
        int levels;
        bool alphaTest;
        const char* name;
    };
    std::vector<Case> cases;
    cases.push_back({scene::loadScene(kAssets / "scenes/cornell-sun.gltf"), 6, true, "cornell-sun 64^3"});
    cases.push_back({test::sponza(), 7, false, "sponza 128^3, alpha test off"});
    cases.push_back({test::sponza(), 7, true, "sponza 128^3"});
    {
        // A floor, and a wall that the alpha test cuts away whole (alpha 0 under a cutoff of 0.5): the check
        // must not count the wall's voxels, which the tree does not have.
        test::GltfWriter w;
        const int floor = w.addMaterial({});
        test::TestMaterial clear;
        clear.baseColor = {0.8f, 0.8f, 0.8f, 0.0f};
        clear.alphaMask = true;
        const int wall = w.addMaterial(clear);
        w.addQuad({-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, floor);
        w.addQuad({-1, 0, 0}, {1, 0, 0}, {1, 1.5f, 0}, {-1, 1.5f, 0}, wall);
        cases.push_back({scene::loadScene(w.write(test::testOutputDir("octree"), "cut-wall")), 6, true,
                         "a wall the alpha test cuts away"});
    }
    for (auto& c : cases) {
        OctreeRig rig(c.scene, c.levels);
        rig.builder.settings.alphaTest = c.alphaTest;
        // A pool cap below a full tree's, so that the check runs, and far above what the scene needs.
        rig.builder.settings.maxNodeCapacity = std::size_t(1) << (3 * c.levels - 1);
        rig.build();
        ASSERT_TRUE(rig.builder.nodeCheck().has_value()) << c.name;
        const voxel::NodeCheck& check = *rig.builder.nodeCheck();
        const auto tree = rig.builder.readBack();
        const std::uint64_t interior = interiorNodes(tree, check.coarseLevel);
        std::printf(
            "%s: check at %d^3: %llu occupied, at least %llu nodes; the tree: %llu with children, %llu "
            "nodes\n",
            c.name, 1 << check.coarseLevel, static_cast<unsigned long long>(check.occupied),
            static_cast<unsigned long long>(check.nodesAtLeast), static_cast<unsigned long long>(interior),
            static_cast<unsigned long long>(rig.builder.stats().nodes));
        EXPECT_EQ(check.coarseLevel, c.levels - 1) << c.name;
        EXPECT_LE(check.nodesAtLeast, rig.builder.stats().nodes) << c.name;
        EXPECT_LE(check.occupied, interior + interior / 1000) << c.name;  // slack voxels: docs/robustness.md
        EXPECT_GE(check.occupied, interior - interior / 1000) << c.name;  // and tight
    }
}

// A tree that needs more nodes than the pool may hold is refused before it is voxelized at its resolution.
TEST_F(Octree, ATreeThePoolCannotHoldIsRefusedBeforeTheBuild) {
    const scene::Scene s = scene::loadScene(kAssets / "scenes/cornell-sun.gltf");
    OctreeRig rig(s, 7);
    rig.builder.settings.maxNodeCapacity = 4096;
    rig.profiler.beginFrame();
    try {
        rig.builder.update(rig.gpu, rig.profiler);
        ADD_FAILURE() << "a tree the pool cannot hold did not throw";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("nodes at 128^3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("voxels at 64^3"), std::string::npos) << e.what();
    }
    rig.profiler.endFrame();
    EXPECT_TRUE(std::none_of(rig.profiler.lastFrame().begin(), rig.profiler.lastFrame().end(),
                             [](const auto& stage) { return stage.first == voxel::kStageVoxelize; }));
    ASSERT_TRUE(rig.builder.nodeCheck().has_value());
    EXPECT_GT(rig.builder.nodeCheck()->nodesAtLeast, 4096u);
    // With room for it, the same tree builds, and has at least the nodes the check said.
    rig.builder.settings.maxNodeCapacity = 1u << 20;
    rig.build();
    EXPECT_GE(rig.builder.stats().nodes, rig.builder.nodeCheck()->nodesAtLeast);
}

// Leaves whose fragments outnumber what the packed 16-bit sums take (kPackedSumFragments) add the rest to
// the spill table; their values are still the CPU reference's, and a spill table too small grows.
TEST_F(Octree, CrowdedLeavesSpillAndKeepTheirValues) {
    test::GltfWriter w;
    int materials[3];
    const glm::vec4 colours[3] = {
        {0.9f, 0.2f, 0.1f, 1.0f}, {0.1f, 0.8f, 0.3f, 1.0f}, {0.2f, 0.3f, 1.0f, 1.0f}};
    for (int i = 0; i < 3; ++i) {
        test::TestMaterial m;
        m.baseColor = colours[i];
        materials[i] = w.addMaterial(m);
    }
    // The cube is [0, 1]^3 (two tiny triangles at the corners), voxels 1/32 wide. Each stack: 400 small
    // triangles, tilted this way and that, within a voxel or two, so that each gets 400 fragments.
    const glm::vec3 corners[2] = {glm::vec3(0.0f), glm::vec3(1.0f)};
    w.addTriangles({corners[0], corners[0] + glm::vec3(1e-3f, 0, 0), corners[0] + glm::vec3(0, 1e-3f, 0)}, {},
                   materials[0]);
    w.addTriangles({corners[1], corners[1] - glm::vec3(1e-3f, 0, 0), corners[1] - glm::vec3(0, 1e-3f, 0)}, {},
                   materials[0]);
    constexpr int kStacks = 3, kPerStack = 400;
    for (int s = 0; s < kStacks; ++s) {
        const glm::vec3 o = glm::vec3(0.5f + 0.125f * static_cast<float>(s), 0.5f, 0.5f) + glm::vec3(0.004f);
        for (int k = 0; k < kPerStack; ++k) {
            const float z = 0.012f * static_cast<float>(k) / kPerStack;
            const float tilt = 0.002f * static_cast<float>(k % 5);
            w.addTriangles(
                {o + glm::vec3(0, 0, z), o + glm::vec3(0.02f, 0, z + tilt), o + glm::vec3(0, 0.02f, z)}, {},
                materials[k % 3]);
        }
    }
    const scene::Scene scene = scene::loadScene(w.write(test::testOutputDir("octree"), "crowded-leaves"));
    OctreeRig rig(scene, 5);
    rig.builder.settings.initialSpillCapacity = 1;  // three crowded leaves: the table must grow
    rig.build();
    const auto fragments = rig.builder.readFragments();
    std::unordered_map<std::uint64_t, int> perVoxel;
    for (const auto& f : fragments) ++perVoxel[octree::OctreeSnapshot::key(gpu::fragmentPosition(f))];
    int crowded = 0;
    for (const auto& [key, n] : perVoxel) crowded += n > static_cast<int>(gpu::kPackedSumFragments);
    const auto& st = rig.builder.stats();
    std::printf("crowded leaves: %d with over %u fragments; %llu spilled, %d spill-table grows\n", crowded,
                gpu::kPackedSumFragments, static_cast<unsigned long long>(st.spilledLeaves), st.spillGrows);
    EXPECT_GE(crowded, kStacks);  // a stack may straddle two voxels of the grid's (padded) cube
    EXPECT_EQ(st.spilledLeaves, static_cast<std::uint64_t>(crowded));
    EXPECT_GT(st.spillGrows, 0);
    const auto ref = cpu::referenceOctree(fragments, 5, octree::maxEmission(scene));
    expectSameTree(rig.builder.readBack(), ref, "crowded leaves", /*exactNormals=*/false);
}
