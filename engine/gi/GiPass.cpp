#include "gi/GiPass.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "gl/Dispatch.h"
#include "gl/State.h"
#include "ui/SettingsUi.h"

namespace svogi::gi {

namespace {
constexpr GLbitfield kBarriers = GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                                 GL_TEXTURE_FETCH_BARRIER_BIT | GL_COMMAND_BARRIER_BIT;
constexpr float kPi = 3.14159265358979f;
constexpr std::uint32_t kDefaultTreeSteps = 8u - gpu::topMapLevel(8u);
constexpr bool descentStepsSuffice() {
    for (std::uint32_t levels = 1; levels < gpu::kMaxLevels; ++levels)
        if (levels - gpu::topMapLevel(levels) > gpu::kMaxDescentSteps) return false;
    return true;
}
static_assert(descentStepsSuffice(), "shaders/gi/sample.glsl writes out kMaxDescentSteps descent steps");
}  // namespace

void GiPass::drawUi() {
    ui::drawSettings(settings);
    // One ring's share of the light (setConeRing): what each ring of the cone set brings.
    const int count = std::clamp(settings.coneCount, 1, static_cast<int>(gpu::kMaxCones));
    const int rings = coneRings(count);
    if (coneRing_ && *coneRing_ >= rings) coneRing_.reset();  // the cone count changed under it
    glm::vec4 cones[gpu::kMaxCones];
    coneSet(count, glm::radians(settings.apertureDeg), cones);
    std::string labels = std::string("every cone") + '\0';
    for (int r = 0, first = 0; r < rings; ++r) {
        int members = 0;
        for (int i = 0; i < count; ++i) members += coneRingOf(count, i) == r ? 1 : 0;
        while (coneRingOf(count, first) != r) ++first;
        char label[64];
        std::snprintf(label, sizeof label, "%s at %.0f deg (%d cone%s)", r == 0 ? "the centre" : "a ring",
                      glm::degrees(std::acos(std::clamp(cones[first].z, -1.0f, 1.0f))), members,
                      members == 1 ? "" : "s");
        labels += std::string(label) + '\0';
    }
    int shown = coneRing_ ? *coneRing_ + 1 : 0;
    if (ImGui::Combo("light of", &shown, labels.c_str()))
        coneRing_ = shown == 0 ? std::nullopt : std::optional<int>(shown - 1);
    // Reading the count waits for the last trace: a debug figure, shown only while the trace is spread.
    if (settings.spreadFrames > 1 && traceList_)
        ImGui::Text("spread: the last frame traced %.0f %% of the surface pixels",
                    100.0 * lastTracedFraction());
    else if (settings.sampling == TraceSampling::Adaptive && adaptiveCountsWritten_ >= 2) {
        gpu::TraceList header{};  // the last frame's (this one's may still be in flight)
        adaptiveCounts_[adaptiveCountNext_].download(0, sizeof header, &header);
        ImGui::Text("adaptive: the finest grid traced %.0f %% of its surface pixels",
                    header.surfaces > 0 ? 100.0 * header.count / header.surfaces : 0.0);
    }
}

GiPass::GiPass(gl::ProgramRegistry& programs)
    : registry_(programs),
      inject_({{GL_COMPUTE_SHADER, "gi/inject.comp"}}),
      radianceMipmap_({{GL_COMPUTE_SHADER, "gi/radiance_mipmap.comp"}}),
      upsample_({{GL_COMPUTE_SHADER, "gi/upsample.comp"}}),
      reproject_({{GL_COMPUTE_SHADER, "gi/reproject.comp"}}),
      fillHoles_({{GL_COMPUTE_SHADER, "gi/fill_holes.comp"}}),
      refine_({{GL_COMPUTE_SHADER, "gi/refine.comp"}}) {
    for (gl::Program* p : {&inject_, &radianceMipmap_, &upsample_, &reproject_, &fillHoles_, &refine_})
        registry_.add(p);
    // Built now, so that a shader error shows at start: the steps of every tree up to 256^3.
    traceProgram(static_cast<int>(kDefaultTreeSteps), TraceRecords::None, GiSettings{});
}

gl::Program& GiPass::traceProgram(int steps, TraceRecords records, const GiSettings& s) {
    TraceVariant& v = trace_[static_cast<int>(records)];
    const TraceDefines wanted{steps, s.entrySide, s.levelBlend, s.quadrantWalls, s.coneRays};
    if (!v.program || v.defines != wanted) {
        // The entry-side test, the level blend, the quadrant walls and the rays per cone compiled in or out:
        // llvmpipe would run both sides of a branch on a uniform for every node.
        std::vector<std::string> defines{"SVOGI_DESCENT_STEPS=" + std::to_string(steps),
                                         std::string("SVOGI_ENTRY_SIDE=") + (s.entrySide ? "1" : "0"),
                                         std::string("SVOGI_LEVEL_BLEND=") + (s.levelBlend ? "1" : "0"),
                                         std::string("SVOGI_QUADRANT_WALLS=") + (s.quadrantWalls ? "1" : "0"),
                                         "SVOGI_CONE_RAYS=" + std::to_string(s.coneRays)};
        if (records == TraceRecords::Costs) defines.push_back("SVOGI_COUNT=1");
        if (records == TraceRecords::Probe) defines.push_back("SVOGI_PROBE=1");
        auto program = std::make_unique<gl::Program>(
            std::vector<gl::ShaderStage>{{GL_COMPUTE_SHADER, "gi/cone_trace.comp"}}, defines);
        if (v.program) registry_.remove(v.program.get());
        v.program = std::move(program);
        v.defines = wanted;
        registry_.add(v.program.get());
    }
    return *v.program;
}

GiPass::~GiPass() {
    for (gl::Program* p : {&inject_, &radianceMipmap_, &upsample_, &reproject_, &fillHoles_, &refine_})
        registry_.remove(p);
    for (TraceVariant& v : trace_)
        if (v.program) registry_.remove(v.program.get());
}

namespace {
// The cones of the set's first ring after the centre cone (coneSet, coneRingOf): all the others up to 8
// cones, a third of them beyond.
int innerRingCones(int count) {
    return count <= 8 ? count - 1 : count / 3;
}
}  // namespace

void GiPass::coneSet(int count, float aperture, glm::vec4* out) {
    count = std::clamp(count, 1, static_cast<int>(gpu::kMaxCones));
    if (count == 1) {
        out[0] = glm::vec4(0, 0, 1, kPi);
        return;
    }
    // Up to 8 cones: a centre cone with the cosine-weighted share of its own half-angle (sin^2) and one ring
    // splitting the rest. More cones: every cone an equal share, in two rings (a third of them in the inner
    // one, the outer staggered by half a step), since one ring of many narrow cones leaves the zenith and
    // the horizon uncovered. Each ring sits at the polar angle that halves its band's cosine-weighted
    // measure.
    const bool twoRings = count > 8;
    const float half = std::min(0.5f * aperture, 1.2f);
    const float centreShare = twoRings ? 1.0f / static_cast<float>(count) : std::sin(half) * std::sin(half);
    out[0] = glm::vec4(0, 0, 1, kPi * centreShare);
    const int inner = innerRingCones(count);
    const int rings[2] = {inner, count - 1 - inner};
    float covered = centreShare;  // cosine-weighted measure (sin^2 of the polar angle) below the ring
    int k = 1;
    for (int r = 0; r < 2; ++r) {
        if (rings[r] == 0) continue;
        const float share =
            twoRings ? static_cast<float>(rings[r]) / static_cast<float>(count) : 1.0f - centreShare;
        const float polar = std::asin(std::sqrt(covered + 0.5f * share));
        for (int i = 0; i < rings[r]; ++i, ++k) {
            const float phi = 2.0f * kPi * (static_cast<float>(i) + 0.5f * static_cast<float>(r)) /
                              static_cast<float>(rings[r]);
            out[k] = glm::vec4(std::sin(polar) * std::cos(phi), std::sin(polar) * std::sin(phi),
                               std::cos(polar), kPi * share / static_cast<float>(rings[r]));
        }
        covered += share;
    }
}

int GiPass::coneRings(int count) {
    count = std::clamp(count, 1, static_cast<int>(gpu::kMaxCones));
    const int inner = innerRingCones(count);
    return 1 + (inner > 0 ? 1 : 0) + (count - 1 - inner > 0 ? 1 : 0);
}
int GiPass::coneRingOf(int count, int cone) {
    count = std::clamp(count, 1, static_cast<int>(gpu::kMaxCones));
    return cone == 0 ? 0 : cone <= innerRingCones(count) ? 1 : 2;
}

void GiPass::inject(const res::OctreeGpu& tree, const res::ShadowMap& shadow, platform::Profiler& profiler) {
    if (!tree.built) return;
    const std::uint32_t L = static_cast<std::uint32_t>(tree.levels());
    {
        platform::Profiler::Scope scope(profiler, "inject");
        gpu::InjectParams p{};
        p.sunShadows = settings.sunShadowInjection ? 1u : 0u;
        p.punctualShadows = settings.punctualShadowInjection ? 1u : 0u;
        p.normalOffset = settings.injectionNormalOffset;
        p.enclosedEmitters = settings.dropEnclosedEmitters ? 1u : 0u;
        p.facesMean = settings.facesMeanIrradiance ? 1u : 0u;
        injectParams_.update(p);
        injectParams_.bind(gpu::kUboPassExtra);
        shadow.bind();
        res::dispatchLevel(tree, levelParams_, inject_, L);
    }
    {
        platform::Profiler::Scope scope(profiler, "radiance_mipmap");
        for (int level = static_cast<int>(L) - 1; level >= 0; --level)
            res::dispatchLevel(tree, levelParams_, radianceMipmap_, static_cast<std::uint32_t>(level));
    }
}

void GiPass::readCosts(bool listed) {
    std::uint32_t raw[2 * gpu::kCountSlots] = {};
    counts_.download(0, sizeof(raw), raw);
    auto sum = [&](std::uint32_t slot) {
        return static_cast<std::uint64_t>(raw[2 * slot]) |
               (static_cast<std::uint64_t>(raw[2 * slot + 1]) << 32);
    };
    costs_ = TraceCosts{};
    costs_.pixels = sum(gpu::kCountSlotPixels);
    costs_.surfacePixels = costs_.pixels;
    if (listed) {  // the list's header counted the surface pixels of the grid it was made for
        gpu::TraceList header{};
        traceList_.download(0, sizeof header, &header);
        costs_.surfacePixels = header.surfaces;
    }
    const double n = costs_.pixels > 0 ? static_cast<double>(costs_.pixels) : 1.0;
    auto kind = [&](std::uint32_t first) {
        TraceCosts::Kind k;
        k.steps = static_cast<double>(sum(first + gpu::kCountSteps)) / n;
        k.descents = static_cast<double>(sum(first + gpu::kCountDescents)) / n;
        k.levels = static_cast<double>(sum(first + gpu::kCountLevels)) / n;
        k.words = static_cast<double>(sum(first + gpu::kCountWords)) / n;
        k.fetches = static_cast<double>(sum(first + gpu::kCountFetches)) / n;
        k.samples = static_cast<double>(sum(first + gpu::kCountSamples)) / n;
        return k;
    };
    costs_.diffuse = kind(gpu::kCountSlotDiffuse);
    costs_.specular = kind(gpu::kCountSlotSpecular);
}

void GiPass::readProbe() {
    gpu::ProbeRecord raw{};
    probeRecord_.download(0, sizeof(raw), &raw);
    if (raw.header.x != 1u) return;  // no surface there
    ConeProbe p;
    p.albedo = glm::vec3(raw.albedo);
    p.apertureRad = raw.albedo.w;
    p.diffuse = glm::vec3(raw.light);
    p.ao = raw.light.w;
    p.specular = glm::vec3(raw.specular);
    p.specularApertureRad = raw.specular.w;
    p.specularTraced = raw.header.z != 0u;
    const std::uint32_t cones = std::min(raw.header.y, gpu::kMaxCones) + (p.specularTraced ? 1u : 0u);
    for (std::uint32_t i = 0; i < cones; ++i) {
        const gpu::ProbeCone& c = raw.cones[i];
        p.cones.push_back({.direction = glm::vec3(c.direction),
                           .weight = c.direction.w,
                           .radiance = glm::vec3(c.radiance),
                           .opacity = c.radiance.w,
                           .nearField = c.march.x,
                           .wallDistance = c.march.y,
                           .steps = static_cast<int>(c.march.z),
                           .wallFill = c.march.w});
    }
    if (raw.stepHeader.x < cones) {
        p.stepsCone = static_cast<int>(raw.stepHeader.x);
        p.stepsMarched = static_cast<int>(raw.stepHeader.y);
        p.quadrants = static_cast<int>(raw.stepHeader.z);
        p.quadrantWalls = raw.quadrantWalls;
        p.quadrantFill = raw.quadrantFill;
        for (std::uint32_t i = 0; i < std::min(raw.stepHeader.y, gpu::kProbeSteps); ++i) {
            const gpu::ProbeStep& s = raw.steps[i];
            p.steps.push_back({.distance = s.where.x,
                               .level = s.where.y,
                               .diameter = s.where.z,
                               .open = static_cast<unsigned>(s.where.w),
                               .opacity = s.opacity,
                               .light = s.light});
        }
    }
    lastProbe_ = std::move(p);
}

void GiPass::reprojectHistory(const res::GBufferTextures& gbuffer, int tw, int th,
                              const gpu::ConeParams& cone, int treeLevels, const glm::mat4& viewProj,
                              platform::Profiler& profiler) {
    platform::Profiler::Scope scope(profiler, "reproject");
    const int spread = std::clamp(settings.spreadFrames, 2, static_cast<int>(gpu::kMaxSpreadFrames));
    if (!spread_[0].diffuse || spread_[0].diffuse.desc().width != tw ||
        spread_[0].diffuse.desc().height != th) {
        for (Traced& t : spread_) {
            t.diffuse = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, tw, th, 1, 1}, "gi.spread.diffuse");
            t.specular = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, tw, th, 1, 1}, "gi.spread.specular");
            t.surface = gl::Texture({GL_TEXTURE_2D, GL_RGBA32UI, tw, th, 1, 1}, "gi.spread.surface");
        }
        historyValid_ = false;
    }
    // Light traced with other cone settings, or through another octree resolution, is not this light: trace
    // every pixel once more.
    if (std::memcmp(&cone, &previousCone_, sizeof cone) != 0 || treeLevels != previousLevels_)
        historyValid_ = false;
    previousCone_ = cone;
    previousLevels_ = treeLevels;
    current_ = 1 - current_;
    const Traced& now = spread_[current_];
    const Traced& last = spread_[1 - current_];
    ensureTraceList(static_cast<std::size_t>(tw) * static_cast<std::size_t>(th));
    gpu::ReprojectParams p{};
    p.previousViewProj = previousViewProj_;
    p.spreadFrames = static_cast<std::uint32_t>(spread);
    p.phase = spreadFrame_ % p.spreadFrames;
    p.historyValid = historyValid_ ? 1u : 0u;
    p.pixelScale = cone.pixelScale;
    p.fillHoles = settings.spreadFillHoles ? 1u : 0u;
    reprojectParams_.update(p);
    reprojectParams_.bind(gpu::kUboPassExtra);
    resetTraceList();
    glBindImageTexture(gpu::kImageDiffuseOut, now.diffuse.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(gpu::kImageSpecularOut, now.specular.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(gpu::kImageDiffuseIn, last.diffuse.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    glBindImageTexture(gpu::kImageSpecularIn, last.specular.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    glBindImageTexture(gpu::kImageSurfaceOut, now.surface.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32UI);
    glBindImageTexture(gpu::kImageSurfaceIn, last.surface.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32UI);
    gbuffer.bindForReading();
    reproject_.use();
    glDispatchCompute(gl::groupCount(tw, gpu::kTraceGroupSize), gl::groupCount(th, gpu::kTraceGroupSize), 1);
    glMemoryBarrier(kBarriers);
    previousViewProj_ = viewProj;
    ++spreadFrame_;
    historyValid_ = true;
}

void GiPass::ensureTraceList(std::size_t pixels) {
    const std::size_t bytes = sizeof(gpu::TraceList) + sizeof(std::uint32_t) * pixels;
    if (!traceList_ || traceList_.size() < bytes)
        traceList_ = gl::Buffer(bytes, nullptr, GL_DYNAMIC_STORAGE_BIT, "gi.traceList");
}

void GiPass::resetTraceList() {
    const gpu::TraceList empty{0u, 1u, 1u, 0u, 0u, 0u, 0u, 0u};
    traceList_.upload(0, sizeof empty, &empty);
    traceList_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboTraceList);
}

void GiPass::dispatchTraceList() {
    // The list's header is the dispatch: groups counted as pixels were appended.
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, traceList_.id());
    glDispatchComputeIndirect(0);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

void GiPass::traceAdaptive(gl::Program& program, gpu::ConeParams c, int w, int h) {
    const int levels = std::clamp(settings.adaptiveLevels, 1, static_cast<int>(gpu::kMaxAdaptiveLevels));
    // Grid k traces every 2^k-th pixel; grid 0 is the image.
    for (int k = 1; k <= levels; ++k) {
        const int gw = (w + (1 << k) - 1) >> k, gh = (h + (1 << k) - 1) >> k;
        Traced& g = adaptive_[k - 1];
        if (!g.diffuse || g.diffuse.desc().width != gw || g.diffuse.desc().height != gh) {
            g.diffuse = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, gw, gh, 1, 1}, "gi.adaptive.diffuse");
            g.specular = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, gw, gh, 1, 1}, "gi.adaptive.specular");
        }
    }
    ensureTraceList(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    const auto bindTargets = [](const gl::Texture& diffuse, const gl::Texture& specular) {
        glBindImageTexture(gpu::kImageDiffuseOut, diffuse.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        glBindImageTexture(gpu::kImageSpecularOut, specular.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    };
    // The coarsest grid, traced whole.
    const Traced& coarsest = adaptive_[levels - 1];
    c.pixelScale = 1u << levels;
    c.pixelList = 0u;
    coneParams_.update(c);
    coneParams_.bind(gpu::kUboPassExtra);
    bindTargets(coarsest.diffuse, coarsest.specular);
    program.use();
    glDispatchCompute(gl::groupCount(coarsest.diffuse.desc().width, gpu::kTraceGroupSize),
                      gl::groupCount(coarsest.diffuse.desc().height, gpu::kTraceGroupSize), 1);
    glMemoryBarrier(kBarriers);
    // Each finer grid: interpolated where its coarse neighbours agree, the rest listed and traced.
    for (int k = levels; k >= 1; --k) {
        const Traced& coarse = adaptive_[k - 1];
        const gl::Texture& diffuse = k == 1 ? diffuse_ : adaptive_[k - 2].diffuse;
        const gl::Texture& specular = k == 1 ? specular_ : adaptive_[k - 2].specular;
        resetTraceList();
        gpu::RefineParams r{};
        r.fineScale = 1u << (k - 1);
        r.modulate = k == 1 ? 1u : 0u;
        r.tolerance = settings.adaptiveTolerance;
        refineParams_.update(r);
        refineParams_.bind(gpu::kUboPassExtra);
        bindTargets(diffuse, specular);
        glBindImageTexture(gpu::kImageDiffuseIn, coarse.diffuse.id(), 0, GL_FALSE, 0, GL_READ_ONLY,
                           GL_RGBA16F);
        glBindImageTexture(gpu::kImageSpecularIn, coarse.specular.id(), 0, GL_FALSE, 0, GL_READ_ONLY,
                           GL_RGBA16F);
        refine_.use();
        glDispatchCompute(gl::groupCount(diffuse.desc().width, gpu::kTraceGroupSize),
                          gl::groupCount(diffuse.desc().height, gpu::kTraceGroupSize), 1);
        glMemoryBarrier(kBarriers);
        c.pixelScale = 1u << (k - 1);
        c.pixelList = 1u;
        coneParams_.update(c);
        coneParams_.bind(gpu::kUboPassExtra);
        program.use();
        dispatchTraceList();
        glMemoryBarrier(kBarriers);
    }
    // The finest grid's count for the panel, read a frame later so that reading it does not wait for the GPU.
    for (gl::Buffer& b : adaptiveCounts_)
        if (!b) b = gl::Buffer(sizeof(gpu::TraceList), nullptr, GL_DYNAMIC_STORAGE_BIT, "gi.adaptiveCount");
    glCopyNamedBufferSubData(traceList_.id(), adaptiveCounts_[adaptiveCountNext_].id(), 0, 0,
                             sizeof(gpu::TraceList));
    adaptiveCountNext_ ^= 1;
    ++adaptiveCountsWritten_;
}

double GiPass::lastTracedFraction() const {
    if (settings.spreadFrames <= 1 || !traceList_) return 1.0;
    gpu::TraceList header{};
    traceList_.download(0, sizeof header, &header);
    return header.surfaces > 0 ? static_cast<double>(header.count) / header.surfaces : 1.0;
}

void GiPass::trace(const res::OctreeGpu& tree, const res::GBufferTextures& gbuffer, const glm::mat4& viewProj,
                   platform::Profiler& profiler) {
    const int w = gbuffer.width, h = gbuffer.height;
    if (!diffuse_ || diffuse_.desc().width != w || diffuse_.desc().height != h) {
        diffuse_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, w, h, 1, 1}, "gi.diffuse");
        specular_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, w, h, 1, 1}, "gi.specular");
    }
    const int scale = settings.sampling == TraceSampling::Half ? 2 : 1;
    const int tw = (w + scale - 1) / scale, th = (h + scale - 1) / scale;
    const bool spread = settings.spreadFrames > 1;
    // Spread over frames, every pixel of the grid is traced in turn: no adaptive grids.
    const bool adaptive = settings.sampling == TraceSampling::Adaptive && !spread;
    if (scale > 1 && !spread &&
        (!halfDiffuse_ || halfDiffuse_.desc().width != tw || halfDiffuse_.desc().height != th)) {
        halfDiffuse_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, tw, th, 1, 1}, "gi.diffuse.half");
        halfSpecular_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, tw, th, 1, 1}, "gi.specular.half");
    }
    const float side = tree.grid.side;
    gpu::ConeParams c{};
    const int count = std::clamp(settings.coneCount, 1, static_cast<int>(gpu::kMaxCones));
    const float aperture = glm::radians(settings.apertureDeg);
    c.coneCount = static_cast<std::uint32_t>(count);
    c.aperture = aperture;
    // No chord of the cube is longer than its diagonal; its side cut short the tilted cones that cross a room
    // (docs/quality.md, "The cones' reach").
    c.maxDistance = settings.maxDistance > 0.0f ? settings.maxDistance : side * std::sqrt(3.0f);
    c.stepFactor = settings.stepFactor;
    c.startOffset = settings.startOffset;
    c.aoDistance = settings.aoDistance > 0.0f ? settings.aoDistance : side / 8.0f;
    c.minSpecularAperture = glm::radians(settings.minSpecularApertureDeg);
    c.specular = settings.specular ? 1u : 0u;
    c.stopAtWall = settings.stopAtWall ? 1u : 0u;
    c.wallTransmittance = settings.wallTransmittance;
    c.wallMargin = settings.wallMargin;
    c.wallFill = settings.wallFill ? 1u : 0u;
    c.pixelScale = static_cast<std::uint32_t>(scale);
    c.footprint = static_cast<std::uint32_t>(settings.footprint);
    c.nearField = settings.nearField ? 1u : 0u;
    c.clipBehind = settings.clipBehind ? 1u : 0u;
    c.pixelList = spread ? 1u : 0u;
    // A probe names a pixel of the image; a trace at half resolution, spread over frames or adaptive has
    // other pixels or traces it in another dispatch.
    const bool probing = probe_ && !counting_ && scale == 1 && !spread && !adaptive;
    c.probeX = probing ? static_cast<std::uint32_t>(probe_->x) : gpu::kProbeNone;
    c.probeY = probing ? static_cast<std::uint32_t>(probe_->y) : gpu::kProbeNone;
    c.probeCone = probing && probeCone_ ? static_cast<std::uint32_t>(*probeCone_) : gpu::kProbeNone;
    lastProbe_.reset();
    coneSet(count, aperture, c.cones);
    if (coneRing_)
        for (int i = 0; i < count; ++i)
            if (coneRingOf(count, i) != *coneRing_) c.cones[i].w = 0.0f;
    if (spread)
        reprojectHistory(gbuffer, tw, th, c, tree.levels(), viewProj, profiler);
    else
        historyValid_ = false;  // a frame traced whole leaves no surfaces to reproject from
    const gl::Texture& diffuseTarget = spread      ? spread_[current_].diffuse
                                       : scale > 1 ? halfDiffuse_
                                                   : diffuse_;
    const gl::Texture& specularTarget = spread      ? spread_[current_].specular
                                        : scale > 1 ? halfSpecular_
                                                    : specular_;
    {
        platform::Profiler::Scope scope(profiler, "trace");
        coneParams_.update(c);
        coneParams_.bind(gpu::kUboPassExtra);
        tree.bindForReading();
        gbuffer.bindForReading();
        const std::uint32_t levels = static_cast<std::uint32_t>(tree.levels());
        const TraceRecords records = counting_ ? TraceRecords::Costs
                                     : probing ? TraceRecords::Probe
                                               : TraceRecords::None;
        gl::Program* program =
            &traceProgram(static_cast<int>(levels - gpu::topMapLevel(levels)), records, settings);
        if (probing) {
            if (!probeRecord_)
                probeRecord_ =
                    gl::Buffer(sizeof(gpu::ProbeRecord), nullptr, GL_DYNAMIC_STORAGE_BIT, "gi.probeRecord");
            probeRecord_.clearToZero();
            probeRecord_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboTraceProbe);
        }
        if (counting_) {
            if (!counts_)
                counts_ = gl::Buffer(2 * gpu::kCountSlots * sizeof(std::uint32_t), nullptr,
                                     GL_DYNAMIC_STORAGE_BIT, "gi.traceCounts");
            counts_.clearToZero();
            counts_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboTraceCounts);
        }
        glBindImageTexture(gpu::kImageDiffuseOut, diffuseTarget.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                           GL_RGBA16F);
        glBindImageTexture(gpu::kImageSpecularOut, specularTarget.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                           GL_RGBA16F);
        program->use();
        if (adaptive) {
            traceAdaptive(*program, c, w, h);
        } else if (spread) {
            dispatchTraceList();
        } else {
            glDispatchCompute(gl::groupCount(tw, gpu::kTraceGroupSize),
                              gl::groupCount(th, gpu::kTraceGroupSize), 1);
        }
        glMemoryBarrier(kBarriers);
        if (counting_) readCosts(adaptive || spread);
        if (probing) readProbe();
    }
    if (spread && settings.spreadFillHoles) {
        // What the last frame could not give and the trace did not trace: from this frame's neighbours.
        platform::Profiler::Scope scope(profiler, "fill_holes");
        const Traced& now = spread_[current_];
        glBindImageTexture(gpu::kImageDiffuseOut, now.diffuse.id(), 0, GL_FALSE, 0, GL_READ_WRITE,
                           GL_RGBA16F);
        glBindImageTexture(gpu::kImageSpecularOut, now.specular.id(), 0, GL_FALSE, 0, GL_READ_WRITE,
                           GL_RGBA16F);
        glBindImageTexture(gpu::kImageSurfaceOut, now.surface.id(), 0, GL_FALSE, 0, GL_READ_ONLY,
                           GL_RGBA32UI);
        fillHoles_.use();
        glDispatchCompute(gl::groupCount(tw, gpu::kTraceGroupSize), gl::groupCount(th, gpu::kTraceGroupSize),
                          1);
        glMemoryBarrier(kBarriers);
    }
    // No image bindings outlive the pass.
    const auto unbindImages = [] {
        for (GLuint unit = 0; unit < gpu::kImageUnits; ++unit)
            glBindImageTexture(unit, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    };
    diffuseOut_ = scale == 1 ? &diffuseTarget : &diffuse_;
    specularOut_ = scale == 1 ? &specularTarget : &specular_;
    if (scale == 1) {
        unbindImages();
        return;
    }
    platform::Profiler::Scope scope(profiler, "upsample");
    glBindImageTexture(gpu::kImageDiffuseOut, diffuse_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(gpu::kImageSpecularOut, specular_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(gpu::kImageDiffuseIn, diffuseTarget.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    glBindImageTexture(gpu::kImageSpecularIn, specularTarget.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    upsample_.use();
    glDispatchCompute(gl::groupCount(w, gpu::kTraceGroupSize), gl::groupCount(h, gpu::kTraceGroupSize), 1);
    glMemoryBarrier(kBarriers);
    unbindImages();
}

}  // namespace svogi::gi
