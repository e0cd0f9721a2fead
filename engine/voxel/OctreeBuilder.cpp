#include "voxel/OctreeBuilder.h"

#include <imgui.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "gl/Dispatch.h"
#include "gl/State.h"
#include "ui/SettingsUi.h"

namespace svogi::voxel {

static_assert(sizeof(gpu::VoxelFragment) == octree::kFragmentBytes);

namespace {

// A grown buffer's capacity: what was needed and a quarter more (a scene that moves needs a little more in
// later frames), in steps of 64 Ki elements. Powers of two left up to half of the list, the tree and the
// leaf sums unused.
std::size_t withRoom(std::size_t needed) {
    constexpr std::size_t kStep = std::size_t(1) << 16;
    return (needed + needed / 4 + kStep - 1) / kStep * kStep;
}

gl::Program compute(const char* file, std::vector<std::string> defines = {}) {
    return gl::Program({{GL_COMPUTE_SHADER, file}}, std::move(defines));
}

std::string emitsDefine(bool emits) {
    return std::string("SVOGI_SCENE_EMITS=") + (emits ? "1" : "0");
}

}  // namespace

const char* voxelizerName(Voxelizer v) {
    switch (v) {
        case Voxelizer::Auto:
            return "auto";
        case Voxelizer::Compute:
            return "compute";
        case Voxelizer::Raster:
            return "raster";
    }
    return "?";
}

std::vector<std::string> OctreeBuilder::voxelizerDefines(VoxelizationMode mode, bool emits) {
    return {std::string("SVOGI_VOXELIZE_THIN=") + (mode == VoxelizationMode::Thin ? "1" : "0"),
            emitsDefine(emits)};
}

OctreeBuilder::OctreeBuilder(gl::ProgramRegistry& programs, const scene::Scene& scene, bool softwareRenderer)
    : registry_(programs),
      maxEmission_(octree::maxEmission(scene)),
      emissive_(octree::emits(scene)),
      voxelizeTileArgs_(compute("voxel/voxelize_tiles_args.comp")),
      reset_(compute("voxel/reset.comp")),
      prepare_(compute("voxel/prepare_fragments.comp")),
      record_(compute("voxel/record_range.comp")),
      tag_(compute("voxel/tag.comp", {"SVOGI_TAG_FROM_CELLS=0"})),
      allocate_(compute("voxel/allocate.comp")),
      initTiles_(compute("voxel/init_tiles.comp", {emitsDefine(emissive_), "SVOGI_INIT_LEAVES=0"})),
      initLeafTiles_(compute("voxel/init_tiles.comp", {emitsDefine(emissive_), "SVOGI_INIT_LEAVES=1"})),
      leafAccumulate_(compute("voxel/leaf_accumulate.comp", {emitsDefine(emissive_)})),
      leafFinalize_(compute("voxel/leaf_finalize.comp", {emitsDefine(emissive_)})),
      mipmap_(compute("voxel/mipmap.comp", {"SVOGI_CHILDREN_ARE_LEAVES=0"})),
      mipmapLeafParents_(compute("voxel/mipmap.comp", {"SVOGI_CHILDREN_ARE_LEAVES=1"})),
      markCells_(compute("voxel/mark_cells.comp")),
      listCells_(compute("voxel/list_cells.comp")),
      mapCells_(compute("voxel/map_cells.comp")),
      tagFromCells_(compute("voxel/tag.comp", {"SVOGI_TAG_FROM_CELLS=1"})),
      topMap_(compute("voxel/top_map.comp")),
      projectedArea_(octree::projectedArea(scene)),
      softwareRenderer_(softwareRenderer) {
    compileVoxelizers(voxelizerMode_);
    for (gl::Program* p : ownPrograms()) registry_.add(p);
    GLint64 block = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
    maxBlockBytes_ = static_cast<std::size_t>(block);
    GLint groups = 0;
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &groups);
    maxGroupsX_ = static_cast<std::uint32_t>(groups);
    counters_ = gl::Buffer(sizeof(gpu::BuildCounters), nullptr, GL_DYNAMIC_STORAGE_BIT, "octree.counters");
    ranges_ = gl::Buffer(gpu::kMaxRanges * sizeof(gpu::LevelRange), nullptr, GL_DYNAMIC_STORAGE_BIT,
                         "octree.ranges");
    dispatch_ = gl::Buffer(gpu::kDispatchSlots * sizeof(gpu::DispatchArgs), nullptr, GL_DYNAMIC_STORAGE_BIT,
                           "octree.dispatch");
    drawArgs_ = gl::Buffer(gpu::kMaxRanges * sizeof(gpu::DrawArgs), nullptr, GL_DYNAMIC_STORAGE_BIT,
                           "octree.drawArgs");
}

OctreeBuilder::~OctreeBuilder() {
    for (gl::Program* p : ownPrograms()) registry_.remove(p);
    for (gl::Program* p : {occupancyTriangles_.get(), occupancyTiles_.get()})
        if (p) registry_.remove(p);
}

std::array<gl::Program*, 20> OctreeBuilder::ownPrograms() {
    return {{&voxelize_,
             &voxelizeTriangles_,
             &voxelizeTiles_,
             &voxelizeTileArgs_,
             &reset_,
             &prepare_,
             &record_,
             &tag_,
             &allocate_,
             &initTiles_,
             &initLeafTiles_,
             &leafAccumulate_,
             &leafFinalize_,
             &mipmap_,
             &mipmapLeafParents_,
             &markCells_,
             &listCells_,
             &mapCells_,
             &tagFromCells_,
             &topMap_}};
}

// The programs that make fragments, for `mode` (the registry holds them by address: assigned in place).
void OctreeBuilder::compileVoxelizers(VoxelizationMode mode) {
    const std::vector<std::string> defines = voxelizerDefines(mode, emissive_);
    voxelize_ = gl::Program({{GL_VERTEX_SHADER, "voxel/voxelize.vert"},
                             {GL_GEOMETRY_SHADER, "voxel/voxelize.geom"},
                             {GL_FRAGMENT_SHADER, "voxel/voxelize.frag"}},
                            defines);
    voxelizeTriangles_ = compute("voxel/voxelize_triangles.comp", defines);
    voxelizeTiles_ = compute("voxel/voxelize_tiles.comp", defines);
    voxelizerMode_ = mode;
}

std::size_t OctreeBuilder::maxFragmentCapacity() const {
    return std::min(settings.maxFragmentCapacity ? settings.maxFragmentCapacity : SIZE_MAX,
                    maxBlockBytes_ / sizeof(gpu::VoxelFragment));
}

std::size_t OctreeBuilder::maxNodeCapacity() const {
    return std::min(settings.maxNodeCapacity ? settings.maxNodeCapacity : SIZE_MAX,
                    maxBlockBytes_ / sizeof(std::uint32_t));
}

void OctreeBuilder::ensureFragmentCapacity(std::size_t fragments) {
    if (fragments == fragmentCapacity_ && fragments_) return;  // also shrinks to a lowered cap
    fragmentCapacity_ = fragments;
    fragments_ = gl::Buffer(fragments * sizeof(gpu::VoxelFragment), nullptr, 0, "octree.fragments");
    fragNode_ = gl::Buffer(fragments * sizeof(std::uint32_t), nullptr, 0, "octree.fragNode");
}

void OctreeBuilder::ensureNodeCapacity(std::size_t nodes) {
    nodes = (nodes + 7) / 8 * 8;
    if (nodes <= nodeCapacity_ && child_) return;
    nodeCapacity_ = nodes;
    const std::size_t bytes = nodes * sizeof(std::uint32_t);
    child_ = gl::Buffer(bytes, nullptr, 0, "octree.child");
    albedo_ = gl::Buffer(bytes, nullptr, 0, "octree.albedo");
    normal_ = gl::Buffer(bytes, nullptr, 0, "octree.normal");
    emission_ = gl::Buffer(emissive_ ? bytes : 16, nullptr, 0, "octree.emission");
    radiance_ = gl::Buffer(bytes, nullptr, 0, "octree.radiance");
    tileData_ =
        gl::Buffer(nodes / 8 * gpu::kTileDataWords * sizeof(std::uint32_t), nullptr, 0, "octree.tileData");
    tilePos_ = gl::Buffer(bytes / 8, nullptr, 0, "octree.tilePos");
    // A scene that emits nothing has no emission sums and no node emission (the leaf programs are compiled
    // without them, and inject reads node emission only when OctreeParams::emissive says so).
    leafSums_ = gl::Buffer(nodes * sizeof(gpu::LeafSums), nullptr, 0, "octree.leafSums");
    leafEmissionSums_ = gl::Buffer(emissive_ ? nodes * sizeof(gpu::LeafEmissionSums) : 16, nullptr, 0,
                                   "octree.leafEmissionSums");
}

void OctreeBuilder::ensureSpillCapacity(std::size_t entries) {
    entries = std::bit_ceil(std::max<std::size_t>(entries, 1));
    if (entries <= spillCapacity_ && spill_) return;
    spillCapacity_ = entries;
    spill_ = gl::Buffer(entries * sizeof(gpu::LeafSpill), nullptr, 0, "octree.leafSpill");
}

void OctreeBuilder::ensureWorkCapacity(std::size_t tiles) {
    if (tiles <= workCapacity_ && work_) return;
    workCapacity_ = tiles;
    work_ = gl::Buffer(tiles * sizeof(gpu::VoxelizeWork), nullptr, 0, "octree.voxelizeWork");
}

Voxelizer OctreeBuilder::voxelizerInUse() const {
    if (settings.voxelizer != Voxelizer::Auto) return settings.voxelizer;
    // Measured on llvmpipe (docs/performance.md): the compute path spreads over every core, the geometry
    // shader runs on one. No hardware GPU has been measured yet, so there it stays the raster path.
    return softwareRenderer_ ? Voxelizer::Compute : Voxelizer::Raster;
}

std::vector<WorkingPart> OctreeBuilder::workingSet() const {
    const std::size_t sums = leafSums_.size() + leafEmissionSums_.size() + spill_.size();
    return {{"fragment_list", fragments_.size() + fragNode_.size()},
            {"leaf_sums", sums},
            {"node_values", albedo_.size() + normal_.size() + emission_.size() + tilePos_.size()},
            {"voxelizer_work", work_.size()},
            {"top_cells", cellGrid_.size() + cellList_.size() + cellListNode_.size() + cellNodes_.size()},
            {"bookkeeping", counters_.size() + ranges_.size() + dispatch_.size() + drawArgs_.size()}};
}

std::size_t OctreeBuilder::workingBytes() const {
    std::size_t b = 0;
    for (const auto& part : workingSet()) b += part.bytes;
    return b;
}

octree::MemoryReport OctreeBuilder::memory() const {
    return octree::memoryReport(stats_, workingBytes());
}

void OctreeBuilder::setParams(std::uint32_t batch, std::uint32_t level, std::uint32_t range) {
    paramValues_.batch = batch;
    paramValues_.level = level;
    paramValues_.range = range;
    paramValues_.maxGroupsX = maxGroupsX_;
    params_.update(paramValues_);
}

void OctreeBuilder::dispatch(gl::Program& p, std::uint32_t slot) {
    p.use();
    dispatchTimer_.run(p.label(), [&] {
        glDispatchComputeIndirect(static_cast<GLintptr>(slot * sizeof(gpu::DispatchArgs)));
    });
    glMemoryBarrier(res::kOctreeBarriers);
}

void OctreeBuilder::dispatchOne(gl::Program& p) {
    p.use();
    dispatchTimer_.run(p.label(), [] { glDispatchCompute(1, 1, 1); });
    glMemoryBarrier(res::kOctreeBarriers);
}

void OctreeBuilder::dispatchLevel(gl::Program& p, std::uint32_t level) {
    for (std::uint32_t b = 0; b < batches_.size(); ++b) {
        const std::uint32_t r = gpu::rangeIndex(b, level);
        setParams(b, level, r);
        dispatch(p, gpu::slotNodes(r));
    }
}

std::uint32_t OctreeBuilder::readCounter(std::size_t offset) const {
    std::uint32_t v = 0;
    counters_.download(offset, sizeof(v), &v);
    return v;
}

// The tree's buffers as readers see them (buffers are reallocated when they grow).
void OctreeBuilder::publishTree() {
    tree_.grid = grid_;
    tree_.batches = static_cast<std::uint32_t>(stats_.batches);
    tree_.fragmentCount = lastBatchFragments_;
    tree_.params = paramValues_;
    tree_.params.batch = tree_.params.level = tree_.params.range = 0;
    tree_.params.maxGroupsX = maxGroupsX_;
    tree_.paramsBlock = params_.id();
    tree_.child = child_.id();
    tree_.tilePos = tilePos_.id();
    tree_.ranges = ranges_.id();
    tree_.albedo = albedo_.id();
    tree_.normal = normal_.id();
    tree_.emission = emission_.id();
    tree_.radiance = radiance_.id();
    tree_.tileData = tileData_.id();
    tree_.topMap = topMapBuffer_.id();
    tree_.fragments = fragments_.id();
    tree_.dispatchArgs = dispatch_.id();
    tree_.drawArgs = drawArgs_.id();
}

// Everything the build's shaders read or write, at their bindings.
void OctreeBuilder::bindBuild() {
    publishTree();
    tree_.bindForReading();
    fragments_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboFragments);
    counters_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboCounters);
    fragNode_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboFragNode);
    dispatch_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboIndirect);
    drawArgs_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboDrawArgs);
    leafSums_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboLeafSums);
    leafEmissionSums_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboLeafEmissionSums);
    spill_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboLeafSpill);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, dispatch_.id());
}

void OctreeBuilder::update(const res::SceneGpu& scene, platform::Profiler& profiler) {
    const bool changed = !tree_.built || builtWith_.levels != settings.levels ||
                         builtWith_.mode != settings.mode || builtWith_.alphaTest != settings.alphaTest ||
                         builtWith_.voxelizer != settings.voxelizer ||
                         builtWith_.leafModel != settings.leafModel;
    if (!settings.rebuildEveryFrame && !changed) return;
    try {
        build(scene, profiler);
    } catch (const std::runtime_error& e) {
        // The first build fails loudly (a command-line resolution the device cannot hold is an error). Later,
        // a setting changed in the panel falls back to the last settings that built, and says so.
        if (!tree_.built) throw;
        spdlog::error("octree: {}; back to {}^3", e.what(), 1 << builtWith_.levels);
        const std::string reason = e.what();
        settings = builtWith_;
        build(scene, profiler);
        stats_.lastEvent = reason + " (back to the last settings that built)";
    }
}

void OctreeBuilder::build(const res::SceneGpu& scene, platform::Profiler& profiler) {
    if (settings.levels < 1 || settings.levels > static_cast<int>(gpu::kMaxLevels) - 1)
        // The table allows 5.. for users; the tests build tiny trees.
        throw std::invalid_argument("octree levels must be 1.." + std::to_string(gpu::kMaxLevels - 1));
    const int L = settings.levels;
    if (settings.mode != voxelizerMode_) compileVoxelizers(settings.mode);
    grid_ = octree::Grid::around(scene.bounds(), L);
    if (grid_.resolution() != voxelFboSize_) {
        voxelFbo_ = gl::Framebuffer::empty(grid_.resolution(), grid_.resolution(), "octree.voxelize");
        voxelFboSize_ = grid_.resolution();
    }
    const std::size_t maxFragments = maxFragmentCapacity();
    const std::size_t maxNodes = maxNodeCapacity();
    refuseIfFragmentsCannotFit(maxFragments);
    ensureFragmentCapacity(
        std::min(std::max(fragmentCapacity_, settings.initialFragmentCapacity), maxFragments));
    ensureNodeCapacity(std::max(nodeCapacity_, settings.initialNodeCapacity));
    ensureSpillCapacity(std::max(spillCapacity_, settings.initialSpillCapacity));
    if (batches_.empty() || batches_.front().firstIndex != 0 || settings.maxFragmentCapacity)
        batches_ = {scene.all()};

    stats_ = octree::OctreeStats{};
    stats_.levels = L;
    stats_.voxelizer = voxelizerName(voxelizerInUse());
    paramValues_.origin = grid_.origin;
    paramValues_.side = grid_.side;
    paramValues_.resolution = static_cast<std::uint32_t>(grid_.resolution());
    paramValues_.levels = static_cast<std::uint32_t>(L);
    paramValues_.alphaTest = settings.alphaTest ? 1u : 0u;
    paramValues_.maxEmission = maxEmission_;
    paramValues_.emissive = emissive_ ? 1u : 0u;
    // Cells two levels above the leaves (at most kMaxCellLevel: their node map stays at 1 MB) build the
    // levels down to theirs; the fragments tag the levels below, the one above the leaves up to 1024^3
    // (docs/performance.md has the measurements).
    paramValues_.cellLevel =
        L >= 3 ? std::min<std::uint32_t>(static_cast<std::uint32_t>(L) - 2, gpu::kMaxCellLevel) : 0;
    paramValues_.topMapLevel = gpu::topMapLevel(static_cast<std::uint32_t>(L));
    paramValues_.leafModel = static_cast<std::uint32_t>(settings.leafModel);
    const std::size_t topMapBytes = gpu::topMapEntries(static_cast<std::uint32_t>(L)) * sizeof(std::uint32_t);
    if (topMapBuffer_.size() != topMapBytes)
        topMapBuffer_ = gl::Buffer(topMapBytes, nullptr, GL_DYNAMIC_STORAGE_BIT, "octree.topMap");
    refuseIfNodesCannotFit(scene);

    for (int attempt = 0; attempt < 16; ++attempt) {
        const bool atLimit = nodeCapacity_ >= maxNodes;
        if (buildOnce(scene, profiler)) {
            builtWith_ = settings;
            publishTree();
            tree_.built = true;
            return;
        }
        if (atLimit) break;  // it overflowed with the largest pool a storage block allows
    }
    throw std::runtime_error("octree: the scene needs more nodes than one storage block holds at " +
                             std::to_string(grid_.resolution()) + "^3 (" + std::to_string(maxNodes) +
                             " nodes)");
}

// Up front, before any work: the triangles' projected area bounds the fragments from below, and more than
// kMaxBatches lists' worth of them cannot be built (the device's storage-block size sets a list's length).
void OctreeBuilder::refuseIfFragmentsCannotFit(std::size_t maxFragments) const {
    const auto atLeast = [&](int levels) {
        const double voxel = static_cast<double>(grid_.side) / static_cast<double>(1 << levels);
        return projectedArea_ / (voxel * voxel);
    };
    const double limit = static_cast<double>(maxFragments) * gpu::kMaxBatches;
    spdlog::debug("octree: at least {:.0f} fragments at {}^3 (the triangles' area), {:.0f} fit",
                  atLeast(settings.levels), grid_.resolution(), limit);
    if (atLeast(settings.levels) <= limit) return;
    int fits = settings.levels;
    while (fits > 1 && atLeast(fits) > limit) --fits;
    throw std::runtime_error("octree: the scene makes at least " +
                             std::to_string(static_cast<std::uint64_t>(atLeast(settings.levels))) +
                             " voxel fragments at " + std::to_string(grid_.resolution()) +
                             "^3 (its triangles' area), more than " + std::to_string(gpu::kMaxBatches) +
                             " lists of " + std::to_string(maxFragments) +
                             " (one storage block of this device each) hold; use --resolution " +
                             std::to_string(1 << fits) + " or lower");
}

// Up front, once per resolution: whether the nodes can fit in the pool that one storage block allows. The
// voxels the opaque triangles occupy on a coarser grid, level c, bound the tree from below without voxelizing
// at full resolution: every occupied voxel has an occupied child (a triangle that touches a box touches one
// of its eight children), so each level below c holds at least 8 * occupied(c) nodes (a tile of children per
// occupied node), and level c at least occupied(c). Alpha-tested triangles are left out (their texels may cut
// every voxel away); voxels a triangle only touches within the overlap test's slack (about one in 10^4,
// docs/robustness.md) are covered by a 1 % discount. A tree as dense as a full one that fits is
// never checked.
void OctreeBuilder::refuseIfNodesCannotFit(const res::SceneGpu& scene) {
    const int L = settings.levels;
    const std::size_t maxNodes = maxNodeCapacity();
    if (settings.mode != VoxelizationMode::Conservative || L < 2) return;  // thin voxels do not nest
    double full = 0.0;
    for (int l = 0; l <= L; ++l) full += std::ldexp(1.0, 3 * l);
    if (full <= static_cast<double>(maxNodes)) return;
    if (nodeCheck_ && nodeCheck_->levels == L && nodeCheck_->maxNodes == maxNodes &&
        nodeCheck_->alphaTest == settings.alphaTest)
        return;  // checked: a moving scene that outgrows the pool is caught by the pool's counter
    // The finest grid below the tree whose bits fit one storage block (and 128 MiB: 1024^3).
    constexpr std::size_t kMaxGridBytes = std::size_t(128) << 20;
    int c = L - 1;
    while (c > 1 && (std::size_t(1) << (3 * c - 3)) > std::min(maxBlockBytes_, kMaxGridBytes)) --c;
    const std::size_t bytes = std::max<std::size_t>(4, std::size_t(1) << std::max(3 * c - 3, 0));
    if (!occupancyTriangles_) {
        std::vector<std::string> defines = voxelizerDefines(VoxelizationMode::Conservative, false);
        defines.push_back("SVOGI_OCCUPANCY=1");  // reads no material
        occupancyTriangles_ = std::make_unique<gl::Program>(
            std::vector<gl::ShaderStage>{{GL_COMPUTE_SHADER, "voxel/voxelize_triangles.comp"}}, defines);
        occupancyTiles_ = std::make_unique<gl::Program>(
            std::vector<gl::ShaderStage>{{GL_COMPUTE_SHADER, "voxel/voxelize_tiles.comp"}}, defines);
        registry_.add(occupancyTriangles_.get());
        registry_.add(occupancyTiles_.get());
    }
    const auto start = std::chrono::steady_clock::now();
    gl::Buffer grid(bytes, nullptr, 0, "octree.occupancy");
    grid.clearToZero();
    grid.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboOccupancy);
    const gpu::OctreeParams tree = paramValues_;
    paramValues_.resolution = 1u << c;
    paramValues_.levels = static_cast<std::uint32_t>(c);
    computeVoxelize(scene, scene.all(), 0, *occupancyTriangles_, *occupancyTiles_);
    paramValues_ = tree;
    setParams(0, 0, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboOccupancy, 0);
    std::vector<std::uint32_t> bits(bytes / 4);
    grid.download(0, bytes, bits.data());
    std::uint64_t occupied = 0;
    for (const std::uint32_t w : bits) occupied += static_cast<std::uint64_t>(std::popcount(w));
    NodeCheck check;
    check.levels = L;
    check.coarseLevel = c;
    check.occupied = occupied;
    check.nodesAtLeast = static_cast<std::uint64_t>(static_cast<double>(occupied) *
                                                    (8.0 * static_cast<double>(L - c) + 1.0) * 0.99);
    check.maxNodes = maxNodes;
    check.alphaTest = settings.alphaTest;
    nodeCheck_ = check;
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    spdlog::debug("octree: {} voxels occupied at {}^3: at least {} nodes at {}^3, {} fit ({:.0f} ms)",
                  occupied, 1 << c, check.nodesAtLeast, 1 << L, maxNodes, ms);
    if (check.nodesAtLeast > maxNodes)
        throw std::runtime_error("octree: the scene needs at least " + std::to_string(check.nodesAtLeast) +
                                 " nodes at " + std::to_string(1 << L) + "^3 (its opaque triangles occupy " +
                                 std::to_string(occupied) + " voxels at " + std::to_string(1 << c) +
                                 "^3), over the " + std::to_string(maxNodes) +
                                 " that one storage block of this device holds; use a lower --resolution");
}

// One attempt; returns false when the node pool overflowed (it has been grown: build again).
bool OctreeBuilder::buildOnce(const res::SceneGpu& scene, platform::Profiler& profiler) {
    const std::uint32_t L = static_cast<std::uint32_t>(settings.levels);
    dispatchTimer_.begin();
    {
        platform::Profiler::Scope scope(profiler, kStageBuild);
        resetTree();
    }
    stats_.fragments = 0;
    stats_.topCells = 0;
    for (std::size_t b = 0; b < batches_.size(); ++b) {
        if (b >= gpu::kMaxBatches)
            throw std::runtime_error("octree: more than " + std::to_string(gpu::kMaxBatches) +
                                     " triangle batches needed at this resolution");
        const std::uint32_t batch = static_cast<std::uint32_t>(b);
        std::uint32_t count = 0;
        {
            platform::Profiler::Scope scope(profiler, kStageVoxelize);
            count = voxelizeBatch(scene, batch);
        }
        if (count > fragmentCapacity_) {
            growOrSplitFragments(b, count);
            --b;  // redo this batch; the tree built by earlier batches stays
            continue;
        }
        stats_.fragments += count;
        lastBatchFragments_ = count;
        {
            platform::Profiler::Scope scope(profiler, kStageBuild);
            bindBuild();
            setParams(batch, 0, 0);
            dispatchOne(prepare_);
            const std::uint32_t first =
                subdivideTopLevels(batch, count);  // cellLevel + 1, or 0 without cells
            for (std::uint32_t level = first; level < L; ++level)
                subdivideLevel(batch, level, level == first && first != 0 ? tagFromCells_ : tag_);
        }
        {
            platform::Profiler::Scope scope(profiler, kStageLeaves);
            accumulateLeaves(batch);
        }
    }
    stats_.batches = static_cast<int>(batches_.size());
    stats_.fragmentCapacity = fragmentCapacity_;
    gpu::BuildCounters counters{};
    counters_.download(0, sizeof(counters), &counters);
    const bool poolGrew = growNodePoolIfFull(counters);  // both may grow before the one rebuild
    if (growSpillIfFull(counters) || poolGrew) return false;
    stats_.spilledLeaves = counters.spillCount;
    {
        platform::Profiler::Scope scope(profiler, kStageBuild);
        writeTopMap();
    }
    {
        platform::Profiler::Scope scope(profiler, kStageLeaves);
        finalizeLeaves();
    }
    {
        platform::Profiler::Scope scope(profiler, kStageMipmap);
        mipmap();
    }
    collectStatistics();
    dispatchTimer_.end();
    return true;
}

// An empty tree: the counters at their capacities, no ranges, the root tile initialized.
void OctreeBuilder::resetTree() {
    gpu::BuildCounters c{};
    c.fragmentCapacity = static_cast<std::uint32_t>(fragmentCapacity_);
    c.tileCapacity = static_cast<std::uint32_t>(nodeCapacity_ / 8);
    c.spillCapacity = static_cast<std::uint32_t>(spillCapacity_);
    counters_.upload(0, sizeof(c), &c);
    spill_.clearToZero();
    ranges_.clearToZero();
    dispatch_.clearToZero();
    drawArgs_.clearToZero();
    setParams(0, 0, 0);
    bindBuild();
    dispatchOne(reset_);
    setParams(0, 0, 0);
    dispatch(initTiles_, gpu::slotNodes(0));
}

// The batch's triangles into the fragment list; returns the fragments it needed (more than the list holds
// when it overflowed).
std::uint32_t OctreeBuilder::voxelizeBatch(const res::SceneGpu& scene, std::uint32_t batch) {
    if (voxelizerInUse() != Voxelizer::Compute) {
        resetVoxelizeCounters();
        setParams(batch, 0, 0);
        rasterizeBatch(scene, batch);
        return readCounter(offsetof(gpu::BuildCounters, fragmentCount));
    }
    const gpu::BuildCounters c =
        computeVoxelize(scene, batches_[batch], batch, voxelizeTriangles_, voxelizeTiles_);
    stats_.voxelizeTiles += c.workCount;
    return c.fragmentCount;
}

void OctreeBuilder::resetVoxelizeCounters() {
    const std::uint32_t zero = 0;
    counters_.upload(offsetof(gpu::BuildCounters, fragmentCount), sizeof(zero), &zero);
    counters_.upload(offsetof(gpu::BuildCounters, workCount), sizeof(zero), &zero);
    const std::uint32_t cap = static_cast<std::uint32_t>(fragmentCapacity_);
    counters_.upload(offsetof(gpu::BuildCounters, fragmentCapacity), sizeof(cap), &cap);
    const std::uint32_t workCap = static_cast<std::uint32_t>(workCapacity_);
    counters_.upload(offsetof(gpu::BuildCounters, workCapacity), sizeof(workCap), &workCap);
}

// The compute voxelizer (`triangles` and `tiles`: the fragment or the occupancy variant) over `range`: a
// thread per triangle, the large ones cut into work tiles voxelized by a thread each. Returns the counters,
// after growing the work list until the tiles fit.
gpu::BuildCounters OctreeBuilder::computeVoxelize(const res::SceneGpu& scene, const res::DrawRange& range,
                                                  std::uint32_t batch, gl::Program& triangles,
                                                  gl::Program& tiles) {
    ensureWorkCapacity(std::max<std::size_t>(workCapacity_, settings.initialWorkCapacity));
    for (;;) {
        resetVoxelizeCounters();
        setParams(batch, 0, 0);
        const std::uint32_t count = range.indexCount / 3;
        scene.bind();
        bindBuild();
        work_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboVoxelizeWork);
        triangles.use();
        glProgramUniform1ui(triangles.id(), gpu::kLocVoxelizeFirstTriangle, range.firstIndex / 3);
        glProgramUniform1ui(triangles.id(), gpu::kLocVoxelizeTriangleCount, count);
        const GLuint groups = gl::groupCount(static_cast<int>(count), gpu::kGroupSize);
        const GLuint x = std::min<GLuint>(std::max<GLuint>(groups, 1), maxGroupsX_);
        dispatchTimer_.run(triangles.label(), [&] { glDispatchCompute(x, (groups + x - 1) / x, 1); });
        glMemoryBarrier(res::kOctreeBarriers);
        dispatchOne(voxelizeTileArgs_);
        dispatch(tiles, gpu::kSlotVoxelizeTiles);
        gpu::BuildCounters c{};
        counters_.download(0, sizeof(c), &c);
        // The work list overflowed: the fragments the tiles would have made are missing. Grow it (the count
        // is exact) and voxelize the batch again.
        if (c.workCount > workCapacity_) {
            const std::size_t maxWork = maxBlockBytes_ / sizeof(gpu::VoxelizeWork);
            if (workCapacity_ >= maxWork)
                throw std::runtime_error(
                    "octree: the compute voxelizer needs " + std::to_string(c.workCount) +
                    " work tiles, more than one storage block holds; use --voxelizer raster");
            const std::size_t grown = std::min(maxWork, withRoom(c.workCount));
            stats_.lastEvent = "voxelizer work list grew from " + std::to_string(workCapacity_) + " to " +
                               std::to_string(grown) + " tiles";
            spdlog::info("octree: {}", stats_.lastEvent);
            ++stats_.workGrows;
            ensureWorkCapacity(grown);
            continue;
        }
        return c;
    }
}

// One draw of the batch's triangles through the conservative geometry shader.
void OctreeBuilder::rasterizeBatch(const res::SceneGpu& scene, std::uint32_t batch) {
    gl::RasterState state;
    state.colorWrite = false;
    state.viewportWidth = state.viewportHeight = grid_.resolution();
    glBindFramebuffer(GL_FRAMEBUFFER, voxelFbo_.id());
    gl::apply(state);
    scene.bind();
    bindBuild();
    voxelize_.use();
    dispatchTimer_.run(voxelize_.label(), [&] { scene.draw(batches_[batch]); });
    glMemoryBarrier(res::kOctreeBarriers);
}

// The batch overflowed the fragment list: grow the list, or, at the storage-block limit, split the batch.
void OctreeBuilder::growOrSplitFragments(std::size_t b, std::uint32_t needed) {
    const std::size_t maxFragments = maxFragmentCapacity();
    if (fragmentCapacity_ < maxFragments) {
        const std::size_t grown = std::min(maxFragments, withRoom(needed));
        stats_.lastEvent = "fragment list grew from " + std::to_string(fragmentCapacity_) + " to " +
                           std::to_string(grown) + " (batch needed " + std::to_string(needed) + ")";
        ensureFragmentCapacity(grown);
        ++stats_.fragmentGrows;
        spdlog::info("octree: {}", stats_.lastEvent);
        return;
    }
    // The count is exact (the counter counts past the list's end), and no batch holds more than the list:
    // when the batches this range needs cannot all be had, say so now rather than after voxelizing them.
    const std::size_t atLeast = (needed + maxFragments - 1) / maxFragments + (batches_.size() - 1);
    if (atLeast > gpu::kMaxBatches)
        throw std::runtime_error("octree: the scene makes at least " + std::to_string(needed) +
                                 " voxel fragments at " + std::to_string(grid_.resolution()) +
                                 "^3, more than " + std::to_string(gpu::kMaxBatches) + " batches of " +
                                 std::to_string(maxFragments) +
                                 " (one storage block each) hold; use a lower --resolution");
    const res::DrawRange r = batches_[b];
    const std::uint32_t tris = r.indexCount / 3;
    if (tris < 2)
        throw std::runtime_error("octree: one triangle makes more fragments than the list can hold");
    // Into as many equal parts as the count asks for, with a quarter to spare (fragments are not spread
    // evenly over the triangles), so that a large overflow costs one more voxelization, not one per halving.
    const std::size_t wanted =
        std::max<std::size_t>(2, (needed + maxFragments * 3 / 4 - 1) / (maxFragments * 3 / 4));
    const std::size_t room = gpu::kMaxBatches - (batches_.size() - 1);
    const std::uint32_t parts =
        static_cast<std::uint32_t>(std::min({wanted, room, static_cast<std::size_t>(tris)}));
    std::vector<res::DrawRange> split;
    for (std::uint32_t p = 0, first = 0; p < parts; ++p) {
        const std::uint32_t end =
            static_cast<std::uint32_t>(static_cast<std::uint64_t>(tris) * (p + 1) / parts);
        split.push_back({r.firstIndex + first * 3, (end - first) * 3});
        first = end;
    }
    batches_[b] = split.front();
    batches_.insert(batches_.begin() + static_cast<std::ptrdiff_t>(b) + 1, split.begin() + 1, split.end());
    ++stats_.batchSplits;
    stats_.lastEvent = "fragment list full at " + std::to_string(fragmentCapacity_) +
                       " fragments: triangles split into " + std::to_string(batches_.size()) + " batches";
    spdlog::info("octree: {}", stats_.lastEvent);
}

// Tag the nodes of `level` that the batch's fragments reach, give each tagged node a tile of children (in
// every batch's range of the level: a later batch reaches nodes an earlier one made), initialize the tiles.
// `tag` is tag_, or tagFromCells_ for the fragments' first level below the top cells.
void OctreeBuilder::subdivideLevel(std::uint32_t batch, std::uint32_t level, gl::Program& tag) {
    setParams(batch, level, 0);
    dispatch(tag, gpu::kSlotFragments);
    record_.use();
    glProgramUniform1ui(record_.id(), gpu::kLocRecordStep, gpu::kRecordBefore);
    dispatchOne(record_);
    for (std::uint32_t b = 0; b <= batch; ++b) {
        const std::uint32_t r = gpu::rangeIndex(b, level);
        setParams(batch, level, r);
        dispatch(allocate_, gpu::slotNodes(r));
    }
    setParams(batch, level, 0);
    glProgramUniform1ui(record_.id(), gpu::kLocRecordStep, gpu::kRecordAfter);
    dispatchOne(record_);
    const std::uint32_t next = gpu::rangeIndex(batch, level + 1);
    setParams(batch, level + 1, next);
    // A thread per node of the new tiles.
    dispatch(level + 1 == static_cast<std::uint32_t>(settings.levels) ? initLeafTiles_ : initTiles_,
             gpu::slotNodes(next));
}

void OctreeBuilder::ensureCellCapacity(std::size_t cells) {
    if (cells <= cellCapacity_ && cellList_) return;
    cellCapacity_ = cells;
    cellList_ = gl::Buffer(cells * sizeof(gpu::VoxelFragment), nullptr, 0, "octree.cellList");
    cellListNode_ = gl::Buffer(cells * sizeof(std::uint32_t), nullptr, 0, "octree.cellListNode");
}

// The levels down to cellLevel from the batch's occupied cells there (shaders/voxel/cells.glsl says why), and
// the map from which the fragments' tag of level cellLevel + 1 takes their nodes at cellLevel - 1 (and steps
// down two levels). Returns the first level the fragments tag (cellLevel + 1, or 0 without cells).
std::uint32_t OctreeBuilder::subdivideTopLevels(std::uint32_t batch, std::uint32_t fragments) {
    const std::uint32_t k = paramValues_.cellLevel;
    if (k == 0) return 0;
    if (cellGridLevel_ != k || !cellGrid_) {
        cellGridLevel_ = k;
        cellGrid_ = gl::Buffer(std::max<std::size_t>(16, (std::size_t(1) << (3 * k)) / 8), nullptr, 0,
                               "octree.cellGrid");
        cellNodes_ = gl::Buffer((std::size_t(1) << (3 * (k - 1))) * sizeof(std::uint32_t), nullptr, 0,
                                "octree.cellNodes");
    }
    cellGrid_.clearToZero();
    cellGrid_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboOccupancy);
    cellNodes_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboCellNodes);
    setParams(batch, 0, 0);
    dispatch(markCells_, gpu::kSlotFragments);
    // The cell list in the fragments' place; its length is counted past its end: grow and list again.
    ensureCellCapacity(std::max<std::size_t>(cellCapacity_, 1u << 12));
    const GLuint words = static_cast<GLuint>(std::max<std::size_t>((std::size_t(1) << (3 * k)) / 32, 1));
    const GLuint groups = gl::groupCount(static_cast<int>(words), gpu::kGroupSize);
    std::uint32_t cells = 0;
    for (;;) {
        const std::uint32_t counts[2] = {0, static_cast<std::uint32_t>(cellCapacity_)};
        counters_.upload(offsetof(gpu::BuildCounters, fragmentCount), sizeof(counts), counts);
        cellList_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboFragments);
        cellListNode_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboFragNode);
        listCells_.use();
        dispatchTimer_.run(listCells_.label(), [&] {
            glDispatchCompute(std::min<GLuint>(groups, maxGroupsX_), (groups + maxGroupsX_ - 1) / maxGroupsX_,
                              1);
        });
        glMemoryBarrier(res::kOctreeBarriers);
        cells = readCounter(offsetof(gpu::BuildCounters, fragmentCount));
        if (cells <= cellCapacity_) break;
        ensureCellCapacity(withRoom(cells));
    }
    dispatchOne(prepare_);
    for (std::uint32_t level = 0; level < k; ++level) subdivideLevel(batch, level, tag_);
    setParams(batch, k, 0);
    dispatch(mapCells_, gpu::kSlotFragments);
    // The cells are the occupied nodes of level k: they tag it too, one pass over thousands of cells instead
    // of one over millions of fragments (the map keeps level k - 1: an eighth of the memory).
    subdivideLevel(batch, k, tag_);
    // The fragments back; their nodes at level k - 1 are in the map, bound for the tag of level k + 1.
    const std::uint32_t counts[2] = {fragments, static_cast<std::uint32_t>(fragmentCapacity_)};
    counters_.upload(offsetof(gpu::BuildCounters, fragmentCount), sizeof(counts), counts);
    bindBuild();
    cellNodes_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboCellNodes);
    dispatchOne(prepare_);
    stats_.topCells += cells;
    return k + 1;
}

// Each fragment of the batch adds its values to its leaf's integer sums.
void OctreeBuilder::accumulateLeaves(std::uint32_t batch) {
    setParams(batch, static_cast<std::uint32_t>(settings.levels), 0);
    dispatch(leafAccumulate_, gpu::kSlotFragments);
}

// Reads the tile counter; when the tree did not fit, grows the pool and returns true (build again).
bool OctreeBuilder::growNodePoolIfFull(const gpu::BuildCounters& c) {
    const std::uint32_t tiles = c.tileCount;
    const std::size_t needed = static_cast<std::size_t>(tiles) * 8;
    if (needed <= nodeCapacity_) return false;
    // The count is a lower bound (nodes past the pool's end were not subdivided): past what one storage
    // block holds, no larger pool can help, so say so now rather than after another whole build.
    if (needed > maxNodeCapacity())
        throw std::runtime_error("octree: the scene needs more than " + std::to_string(needed) +
                                 " nodes at " + std::to_string(grid_.resolution()) + "^3, over the " +
                                 std::to_string(maxNodeCapacity()) +
                                 " that one storage block of this device holds; use a lower --resolution");
    const std::size_t grown = std::min(maxNodeCapacity(), withRoom(static_cast<std::size_t>(tiles) * 8));
    stats_.lastEvent = "node pool grew from " + std::to_string(nodeCapacity_) + " to " +
                       std::to_string(grown) + " nodes (build needed " +
                       std::to_string(static_cast<std::size_t>(tiles) * 8) + ")";
    spdlog::info("octree: {}", stats_.lastEvent);
    ++stats_.nodeGrows;
    ensureNodeCapacity(grown);
    return true;
}

// Reads the spill table's misses; when a crowded leaf found no entry, grows the table and returns true (build
// again). The misses count fragments, not leaves, so the table grows at least enough, and at least twofold.
bool OctreeBuilder::growSpillIfFull(const gpu::BuildCounters& c) {
    if (c.spillMisses == 0) return false;
    // The table's capacity is a power of two (the hash masks with it): the largest one a storage block holds.
    const std::size_t maxEntries = std::bit_floor(maxBlockBytes_ / sizeof(gpu::LeafSpill));
    const std::size_t wanted = std::max(
        2 * spillCapacity_, std::bit_ceil(2 * (static_cast<std::size_t>(c.spillCount) + c.spillMisses)));
    if (spillCapacity_ >= maxEntries)
        throw std::runtime_error("octree: more leaves with over " + std::to_string(gpu::kPackedSumFragments) +
                                 " fragments than one storage block's spill table holds at " +
                                 std::to_string(grid_.resolution()) + "^3");
    stats_.lastEvent = "leaf spill table grew from " + std::to_string(spillCapacity_) + " to " +
                       std::to_string(std::min(wanted, maxEntries)) + " entries";
    spdlog::info("octree: {}", stats_.lastEvent);
    ++stats_.spillGrows;
    ensureSpillCapacity(std::min(wanted, maxEntries));
    return true;
}

// The top map from the finished node graph: a thread per position of its levels.
void OctreeBuilder::writeTopMap() {
    bindBuild();
    setParams(0, 0, 0);
    topMapBuffer_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboTopMap);
    const std::uint32_t entries = gpu::topMapEntries(static_cast<std::uint32_t>(settings.levels));
    stats_.topMapEntries = entries;
    topMap_.use();
    dispatchTimer_.run(topMap_.label(), [&] {
        glDispatchCompute(gl::groupCount(static_cast<int>(entries), gpu::kGroupSize), 1, 1);
    });
    glMemoryBarrier(res::kOctreeBarriers);
}

std::vector<std::uint32_t> OctreeBuilder::readTopMap() const {
    std::vector<std::uint32_t> map(topMapBuffer_.size() / sizeof(std::uint32_t));
    topMapBuffer_.download(0, topMapBuffer_.size(), map.data());
    return map;
}

// Leaf sums to rounded means, over every batch's leaves.
void OctreeBuilder::finalizeLeaves() {
    bindBuild();
    dispatchLevel(leafFinalize_, static_cast<std::uint32_t>(settings.levels));
}

// Interior nodes from their children, bottom-up.
void OctreeBuilder::mipmap() {
    bindBuild();
    for (int level = settings.levels - 1; level >= 0; --level)
        dispatchLevel(level == settings.levels - 1 ? mipmapLeafParents_ : mipmap_,
                      static_cast<std::uint32_t>(level));
}

// Nodes per level, from the level ranges.
void OctreeBuilder::collectStatistics() {
    const std::uint32_t L = static_cast<std::uint32_t>(settings.levels);
    std::vector<gpu::LevelRange> ranges(gpu::kMaxRanges);
    ranges_.download(0, ranges.size() * sizeof(gpu::LevelRange), ranges.data());
    stats_.nodesPerLevel.assign(L + 1, 0);
    stats_.nodesPerLevel[0] = 1;
    for (std::uint32_t b = 0; b < batches_.size(); ++b)
        for (std::uint32_t level = 1; level <= L; ++level)
            stats_.nodesPerLevel[level] += 8ull * ranges[gpu::rangeIndex(b, level)].tileCount;
    stats_.nodes = 0;
    for (auto n : stats_.nodesPerLevel) stats_.nodes += n;
    stats_.nodeCapacity = nodeCapacity_;
}

octree::OctreeSnapshot OctreeBuilder::readBack() const {
    octree::OctreeSnapshot s;
    const std::uint32_t L = static_cast<std::uint32_t>(stats_.levels);
    s.levels = stats_.levels;
    s.nodesPerLevel = stats_.nodesPerLevel;
    s.nodes.resize(L + 1);
    const std::uint32_t tiles = std::min<std::uint32_t>(readCounter(offsetof(gpu::BuildCounters, tileCount)),
                                                        static_cast<std::uint32_t>(nodeCapacity_ / 8));
    const std::size_t n = static_cast<std::size_t>(tiles) * 8;
    std::vector<std::uint32_t> child(n), albedo(n), normal(n), emission(n), tilePos(tiles),
        tileData(static_cast<std::size_t>(tiles) * gpu::kTileDataWords);
    child_.download(0, n * 4, child.data());
    tileData_.download(0, tileData.size() * 4, tileData.data());
    albedo_.download(0, n * 4, albedo.data());
    normal_.download(0, n * 4, normal.data());
    if (emissive_) emission_.download(0, n * 4, emission.data());
    tilePos_.download(0, tiles * 4, tilePos.data());
    std::vector<gpu::LevelRange> ranges(gpu::kMaxRanges);
    ranges_.download(0, ranges.size() * sizeof(gpu::LevelRange), ranges.data());
    for (std::uint32_t b = 0; b < static_cast<std::uint32_t>(stats_.batches); ++b)
        for (std::uint32_t level = 0; level <= L; ++level) {
            const gpu::LevelRange& r = ranges[gpu::rangeIndex(b, level)];
            for (std::uint32_t t = r.firstTile; t < r.firstTile + r.tileCount; ++t)
                for (std::uint32_t i = 0; i < 8; ++i) {
                    const std::uint32_t node = t * 8 + i;
                    if (level == 0 && node != 0) continue;
                    octree::NodeValue v;
                    v.interior = level < L && (child[node] & gpu::kTileMask) != 0;  // leaves: facing bits
                    v.opacity = child[node] >> gpu::kOpacityShift;
                    v.albedo = albedo[node];
                    v.normal = normal[node];
                    v.emission = level == L ? emission[node] : 0;
                    const std::uint32_t ct = child[node] & gpu::kTileMask;
                    v.opacityXYZ = level == L || ct == 0
                                       ? 0
                                       : tileData[ct * gpu::kTileDataWords + gpu::kTileOpacityWord];
                    if (!v.interior && v.opacity == 0 && v.albedo == 0) continue;
                    const glm::uvec3 pos = level == 0 ? glm::uvec3(0)
                                                      : 2u * gpu::unpackPos(tilePos[t]) +
                                                            glm::uvec3(i & 1, (i >> 1) & 1, i >> 2);
                    s.nodes[level][octree::OctreeSnapshot::key(pos)] = v;
                }
        }
    return s;
}

std::uint32_t OctreeBuilder::readFragmentCount() const {
    return std::min<std::uint32_t>(readCounter(offsetof(gpu::BuildCounters, fragmentCount)),
                                   static_cast<std::uint32_t>(fragmentCapacity_));
}

std::vector<gpu::VoxelFragment> OctreeBuilder::readFragments() const {
    const std::uint32_t count = readFragmentCount();
    std::vector<gpu::VoxelFragment> f(count);
    fragments_.download(0, count * sizeof(gpu::VoxelFragment), f.data());
    return f;
}

void OctreeBuilder::drawUi() {
    ui::drawSettings(settings);
    const auto& s = stats_;
    ImGui::Text("%d^3 leaves, cube side %.2f, voxel %.4f", grid_.resolution(), grid_.side, grid_.voxelSize());
    ImGui::Text("voxelizer: %s%s; %llu work tiles", s.voxelizer,
                settings.voxelizer == Voxelizer::Auto ? " (auto)" : "",
                static_cast<unsigned long long>(s.voxelizeTiles));
    ImGui::Text("%llu fragments in %d batch(es); list %llu; %llu crowded leaves spilled",
                static_cast<unsigned long long>(s.fragments), s.batches,
                static_cast<unsigned long long>(s.fragmentCapacity),
                static_cast<unsigned long long>(s.spilledLeaves));
    ImGui::Text(
        "%llu nodes; pool %llu (%.0f%% used)", static_cast<unsigned long long>(s.nodes),
        static_cast<unsigned long long>(s.nodeCapacity),
        s.nodeCapacity ? 100.0 * static_cast<double>(s.nodes) / static_cast<double>(s.nodeCapacity) : 0.0);
    if (!s.lastEvent.empty()) ImGui::TextWrapped("last: %s", s.lastEvent.c_str());
    if (ImGui::BeginTable("levels", 2, ImGuiTableFlags_SizingStretchProp)) {
        for (std::size_t l = 0; l < s.nodesPerLevel.size(); ++l) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::Text("level %zu", l);
            ImGui::TableNextColumn();
            ImGui::Text("%llu", static_cast<unsigned long long>(s.nodesPerLevel[l]));
        }
        ImGui::EndTable();
    }
    const octree::MemoryReport m = memory();
    if (ImGui::BeginTable("memory", 2, ImGuiTableFlags_SizingStretchProp)) {
        auto row = [](const char* name, double mb) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(name);
            ImGui::TableNextColumn();
            ImGui::Text("%.1f MB", mb);
        };
        row("dense 3D texture", m.denseTexture);
        row("full octree", m.fullOctree);
        row("voxel fragment list", m.fragmentList);
        row("SVO (resident)", m.svo);
        row("  of which the top map", m.topMap);
        row("build working set", m.working);
        for (const auto& part : workingSet())
            row(("  " + std::string(part.name)).c_str(), static_cast<double>(part.bytes) / (1 << 20));
        ImGui::EndTable();
    }
}

}  // namespace svogi::voxel
