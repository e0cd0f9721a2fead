#pragma once
// Global illumination from the octree, every frame: light injection into the leaves, radiance mipmapped to
// every level, then voxel cone tracing from the G-buffer (indirect diffuse, indirect specular, AO).
#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <vector>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "platform/Profiler.h"
#include "resources/OctreeGpu.h"
#include "resources/Surfaces.h"
#include "settings/Field.h"
#include "shared/interop.h"

namespace svogi::gi {

enum class Footprint : std::uint32_t { Narrow = gpu::kFootprintNarrow, Wide = gpu::kFootprintWide };
// Which pixels are traced: all; every other one along each axis, upsampled (gi/upsample.comp); or a coarse
// grid, refined level by level where the light is smooth and traced where it is not (gi/refine.comp).
enum class TraceSampling : std::uint32_t { Full = 0, Half = 1, Adaptive = 2 };

// Defaults here; range, unit and help in fields().
struct GiSettings {
    bool enabled = true;
    int coneCount = 12;  // 12 x 45 degrees: docs/quality.md, "Twelve cones"
    float apertureDeg = 45.0f;
    int coneRays = 16;  // since 2026-12-25 (0: each cone marched): docs/quality.md, "The cones as rays"
    float maxDistance = 0.0f;
    float stepFactor = 0.5f;
    float startOffset = 1.5f;
    float aoDistance = 0.0f;
    bool specular = true;
    // Adaptive since 2026-12-25: docs/performance.md, "The adaptive trace".
    TraceSampling sampling = TraceSampling::Adaptive;
    int adaptiveLevels = 2;
    float adaptiveTolerance = 0.1f;
    int spreadFrames = 1;
    bool spreadFillHoles = true;
    Footprint footprint = Footprint::Wide;
    bool nearField = true;
    bool clipBehind = true;
    bool entrySide = true;
    bool levelBlend = true;
    bool stopAtWall = true;
    bool quadrantWalls = true;  // since 2026-12-25: docs/quality.md, "The quadrant walls"
    float wallTransmittance = 0.5f;
    float wallMargin = 1.25f;
    bool wallFill = true;
    float minSpecularApertureDeg = 6.0f;
    float diffuseStrength = 1.0f;
    float specularStrength = 1.0f;
    float aoStrength = 0.5f;
    bool sunShadowInjection = true;
    bool punctualShadowInjection = true;
    float injectionNormalOffset = 1.0f;
    bool dropEnclosedEmitters = true;
    bool facesMeanIrradiance = true;

    static constexpr auto fields() {
        using S = GiSettings;
        using settings::field;
        return std::tuple{
            field<&S::enabled>({.key = "enabled",
                                .label = "GI",
                                .help = "global illumination (off: direct light only)",
                                .cli = "gi"}),
            field<&S::coneCount>({.key = "cones",
                                  .label = "diffuse cones",
                                  .help = "diffuse cones over the hemisphere",
                                  .min = 1,
                                  .max = gpu::kMaxCones,
                                  .cli = "cones"}),
            field<&S::apertureDeg>({.key = "aperture_deg",
                                    .label = "aperture",
                                    .help = "diffuse cone aperture (full angle)",
                                    .unit = "deg",
                                    .min = 10,
                                    .max = 120,
                                    .cli = "aperture"}),
            field<&S::coneRays>(
                {.key = "cone_rays",
                 .label = "rays per cone",
                 .help = "cast each diffuse cone as this many rays over its solid angle, each to the first "
                         "surface it meets and lit by the octree at its share of the cone's width (the "
                         "specular cone is still marched)",
                 .min = 0,
                 .max = gpu::kMaxConeRays,
                 .cli = "cone-rays",
                 .zeroMeans = "march each cone through the filtered octree"}),
            field<&S::maxDistance>({.key = "max_distance",
                                    .label = "max distance",
                                    .help = "how far cones march",
                                    .unit = "world units",
                                    .min = 0.01,
                                    .max = 100,
                                    .cli = "max-distance",
                                    .zeroMeans = "the cube's diagonal"}),
            field<&S::stepFactor>({.key = "step_factor",
                                   .label = "step factor",
                                   .help = "march step as a fraction of the cone's diameter",
                                   .min = 0.1,
                                   .max = 2,
                                   .cli = "step-factor"}),
            field<&S::startOffset>({.key = "start_offset",
                                    .label = "start offset",
                                    .help = "cone origin off the surface along its normal",
                                    .unit = "voxels",
                                    .min = 0,
                                    .max = 4,
                                    .cli = "start-offset"}),
            field<&S::aoDistance>({.key = "ao_distance",
                                   .label = "AO distance",
                                   .help = "distance over which AO gathers opacity",
                                   .unit = "world units",
                                   .min = 0.01,
                                   .max = 20,
                                   .cli = "ao-distance",
                                   .zeroMeans = "1/8 of the cube's side"}),
            field<&S::specular>({.key = "specular",
                                 .label = "specular cone",
                                 .help = "trace the specular cone",
                                 .cli = "specular"}),
            field<&S::sampling>(
                {.key = "sampling",
                 .label = "traced pixels",
                 .help = "full: every pixel; half: every other one along each axis, upsampled by depth and "
                         "normal; adaptive: a coarse grid, each finer grid interpolated where its neighbours "
                         "agree and traced where they do not (the command line's --trace)",
                 .choices = "full|half|adaptive"}),
            field<&S::adaptiveLevels>({.key = "adaptive_levels",
                                       .label = "adaptive levels",
                                       .help = "adaptive trace: the coarse grid traces every 2^levels-th "
                                               "pixel along each axis",
                                       .min = 1,
                                       .max = gpu::kMaxAdaptiveLevels,
                                       .cli = "adaptive-levels"}),
            field<&S::adaptiveTolerance>(
                {.key = "adaptive_tolerance",
                 .label = "adaptive tolerance",
                 .help =
                     "adaptive trace: a pixel takes its neighbours' mean where each one's light is within "
                     "this fraction of that mean (and each lies on its surface); else it is traced",
                 .min = 0,
                 .max = 1,
                 .cli = "adaptive-tolerance"}),
            field<&S::spreadFrames>(
                {.key = "spread_frames",
                 .label = "spread over frames",
                 .help =
                     "trace a part of the pixels each frame, in turn, and reproject the last frames' light "
                     "for the rest (disocclusions are traced at once); a still camera has the full trace "
                     "after this many frames",
                 .unit = "frames",
                 .min = 1,
                 .max = gpu::kMaxSpreadFrames,
                 .cli = "spread"}),
            field<&S::spreadFillHoles>(
                {.key = "spread_fill_holes",
                 .label = "fill disocclusions",
                 .help = "spread over frames: a pixel the last frame cannot give takes its light from this "
                         "frame's neighbours until its turn comes (off: it is traced at once), so that a "
                         "moving camera costs what a still one does",
                 .cli = "spread-fill"}),
            field<&S::footprint>({.key = "footprint",
                                  .label = "cone footprint",
                                  .help = "samples per step: narrow 1, wide 4 across the cone once it is "
                                          "wide (about twice the trace time)",
                                  .cli = "footprint",
                                  .choices = "narrow|wide"}),
            field<&S::nearField>(
                {.key = "near_field",
                 .label = "near-field probe",
                 .help = "probe the first voxel from the surface point itself (light right beside it)",
                 .cli = "near-field"}),
            field<&S::clipBehind>(
                {.key = "clip_behind",
                 .label = "clip behind the surface",
                 .help =
                     "weigh each node by its share in front of the receiving surface (leaves out what lies "
                     "beyond its wall, such as a sunlit roof)",
                 .cli = "clip-behind"}),
            field<&S::entrySide>(
                {.key = "entry_side",
                 .label = "faces from their entry side",
                 .help = "leave out a node's face where the cone starts inside the node's extent along that "
                         "axis and what the face shows lies mostly in the half it enters by (a coarse node's "
                         "view of a wall's sunlit outside, from inside the room)",
                 .cli = "entry-side"}),
            field<&S::levelBlend>(
                {.key = "level_blend",
                 .label = "blend two levels per sample",
                 .help = "each sample blends the two levels around the cone's width (quadrilinear); off: the "
                         "nearest level alone, about 1.5x faster and a little less accurate",
                 .cli = "level-blend"}),
            field<&S::stopAtWall>(
                {.key = "stop_at_wall",
                 .label = "stop cones at walls",
                 .help = "end each cone just past the first wall its axis meets (less leaking)",
                 .cli = "stop-at-wall"}),
            field<&S::quadrantWalls>(
                {.key = "quadrant_walls",
                 .label = "a wall per quadrant",
                 .help = "each quarter of a cone's cross-section ends at its own wall, met by a ray through "
                         "its footprint sample, with its own front-to-back sum (soft shadows of objects "
                         "smaller than the cone); off: the whole cone ends at its axis' wall, about 1.25x "
                         "faster and less accurate",
                 .cli = "quadrant-walls"}),
            field<&S::wallTransmittance>({.key = "wall_transmittance",
                                          .label = "wall transmittance",
                                          .help = "transmittance along the axis that counts as a wall",
                                          .min = 0.01,
                                          .max = 0.99}),
            field<&S::wallMargin>(
                {.key = "wall_margin",
                 .label = "wall margin",
                 .help = "how far past the axis' hit a cone still gathers, as a factor of the hit's distance "
                         "(1: the sealed rooms leak under 1.5 %, the suite is darker: docs/quality.md)",
                 .min = 1,
                 .max = 4,
                 .cli = "wall-margin"}),
            field<&S::wallFill>(
                {.key = "wall_fill",
                 .label = "fill from the wall",
                 .help =
                     "a cone stopped at a wall takes the opacity its march left open from the wall as the "
                     "octree shows it at the cone's width (the march under-occludes a wall one node thick); "
                     "off: that part stays dark",
                 .cli = "wall-fill"}),
            field<&S::minSpecularApertureDeg>({.key = "min_specular_aperture_deg",
                                               .label = "min specular aperture",
                                               .help = "narrowest specular cone",
                                               .unit = "deg",
                                               .min = 1,
                                               .max = 60}),
            field<&S::diffuseStrength>({.key = "diffuse_strength",
                                        .label = "diffuse strength",
                                        .help = "indirect diffuse multiplier in the final view",
                                        .min = 0,
                                        .max = 4}),
            field<&S::specularStrength>({.key = "specular_strength",
                                         .label = "specular strength",
                                         .help = "indirect specular multiplier in the final view",
                                         .min = 0,
                                         .max = 4}),
            field<&S::aoStrength>({.key = "ao_strength",
                                   .label = "AO strength",
                                   .help = "how much AO darkens the indirect terms in the final view",
                                   .min = 0,
                                   .max = 1}),
            field<&S::sunShadowInjection>(
                {.key = "sun_shadow_injection",
                 .label = "sun shadows in injection",
                 .help = "inject the sun through its shadow map (off: unshadowed)"}),
            field<&S::punctualShadowInjection>(
                {.key = "punctual_shadow_injection",
                 .label = "point/spot shadows in injection",
                 .help = "march point and spot light shadows through the octree"}),
            field<&S::injectionNormalOffset>({.key = "injection_normal_offset",
                                              .label = "injection normal offset",
                                              .help = "shadow lookup offset off the voxel centre",
                                              .unit = "voxels",
                                              .min = 0,
                                              .max = 3}),
            field<&S::dropEnclosedEmitters>(
                {.key = "drop_enclosed_emitters",
                 .label = "drop enclosed emitters",
                 .help =
                     "an emitting voxel whose normal's ray meets a surface from behind lies inside a closed "
                     "object (a floor panel under a block standing on it) and emits nothing, as in the "
                     "reference; off: it glows through the object's hollow inside",
                 .cli = "drop-enclosed-emitters"}),
            field<&S::facesMeanIrradiance>(
                {.key = "faces_mean_irradiance",
                 .label = "faces' mean irradiance",
                 .help =
                     "a voxel of several faces (a box's edge) gets the mean of their irradiance, not that of "
                     "their mean normal (1.4 times as much on an edge, whose sunlit outside then shines "
                     "through coarse nodes into the room): off, sunlit rooms are brighter and less accurate "
                     "(docs/quality.md)",
                 .cli = "faces-mean-irradiance"}),
        };
    }
};

// What the last counted trace did, per traced pixel (svogi bench --count): hardware-independent costs that
// predict a GPU's better than llvmpipe's wall clock.
struct TraceCosts {
    struct Kind {
        double steps = 0, descents = 0, levels = 0, words = 0, fetches = 0;
        double samples = 0;  // quadrilinear samples of the octree (kCountSamples)
    };
    std::uint64_t pixels = 0;         // traced pixels that hit a surface
    std::uint64_t surfacePixels = 0;  // the image's pixels that hit one (spread: the traced grid's)
    Kind diffuse, specular;
};

// One pixel's cones as the last probing trace recorded them (svogi render --probe; gpu::ProbeRecord).
struct ConeProbe {
    struct Cone {
        glm::vec3 direction{0.0f};  // the axis, world
        float weight = 0;           // diffuse: its cosine-weighted share (the weights sum to pi); specular: 1
        glm::vec3 radiance{0.0f};   // what it gathered
        float opacity = 0;          // its opacity at the end
        float nearField = 0;        // opacity the near-field probes gave it
        float wallDistance = 0;     // to the nearest wall its quadrants (or axis) met, world; 0: none
        int steps = 0;              // march steps
        float wallFill = 0;         // opacity the wall fill added (the quadrants' mean)
    };
    glm::vec3 albedo{0.0f};
    float apertureRad = 0;    // the diffuse cones'
    glm::vec3 diffuse{0.0f};  // the stored indirect diffuse (albedo applied)
    float ao = 1;
    glm::vec3 specular{0.0f};  // the stored indirect specular
    float specularApertureRad = 0;
    std::vector<Cone> cones;  // the diffuse cones, then the specular one when it was traced
    bool specularTraced = false;
    // The march of one cone step by step (setProbe's `cone`; gpu::ProbeStep), after each step's samples.
    struct Step {
        float distance = 0;       // along the axis, world
        float level = 0;          // sampled (continuous: 0 the root .. the leaves' level)
        float diameter = 0;       // the cone's, world
        unsigned open = 0;        // the quadrants still gathering (bit q: quadrant q)
        glm::vec4 opacity{0.0f};  // each quadrant's so far (one quadrant without the quadrant walls: x)
        glm::vec4 light{0.0f};    // each quadrant's light so far, premultiplied (mean of r, g, b)
    };
    int stepsCone = -1;             // the cone recorded (-1: none; cones.size() - 1 with the specular: it)
    int stepsMarched = 0;           // the steps it took; `steps` holds the first gpu::kProbeSteps of them
    int quadrants = 0;              // 4 with the quadrant walls, 1 without, 0 where it did not march
    glm::vec4 quadrantWalls{0.0f};  // each quadrant's wall distance (world; 0: none)
    glm::vec4 quadrantFill{0.0f};   // the opacity each took from the wall fill
    std::vector<Step> steps;
};

class GiPass {
  public:
    explicit GiPass(gl::ProgramRegistry& programs);
    ~GiPass();
    GiSettings settings;

    // Light injection and radiance mipmap into the tree's nodes (needs the frame UBO bound).
    void inject(const res::OctreeGpu& tree, const res::ShadowMap& shadow, platform::Profiler& profiler);
    // Cone tracing for every G-buffer pixel (spread over frames: for the pixels due this frame and those the
    // last frame's light cannot be reprojected to, from its camera to `viewProj`, this frame's).
    void trace(const res::OctreeGpu& tree, const res::GBufferTextures& gbuffer, const glm::mat4& viewProj,
               platform::Profiler& profiler);

    // With counting on, traces run a variant compiled with SVOGI_COUNT (same images, slower) and record their
    // costs in lastCosts().
    void setCounting(bool on) { counting_ = on; }
    const TraceCosts& lastCosts() const { return costs_; }
    // With a pixel to probe (the traced grid's, GL's y up), traces run a variant compiled with SVOGI_PROBE
    // (same images) that records that pixel's cones in lastProbe(): empty where the pixel holds no surface,
    // and for a trace at half resolution or spread over frames, whose pixels are not the image's.
    // `cone` (diffuse 0 .. coneCount - 1, coneCount: the specular one) also records that cone's march step by
    // step.
    void setProbe(std::optional<glm::ivec2> tracedPixel, std::optional<int> cone = std::nullopt) {
        probe_ = tracedPixel;
        probeCone_ = cone;
    }
    const std::optional<ConeProbe>& lastProbe() const { return lastProbe_; }
    // With a ring (0 .. coneRings(coneCount) - 1), traces give the other cones no weight and skip them, so
    // that the image holds that ring's share of the light: the rings' images add up to the whole set's
    // (svogi render --cone-ring, the voxel estimate's error ring by ring: docs/quality.md).
    void setConeRing(std::optional<int> ring) { coneRing_ = ring; }

    const gl::Texture& diffuse() const { return *diffuseOut_; }    // rgb indirect diffuse, a AO
    const gl::Texture& specular() const { return *specularOut_; }  // rgb indirect specular
    // Spread over frames: the fraction of the surface pixels the last frame traced (downloads: a stall).
    double lastTracedFraction() const;
    void drawUi();

    // The cosine-weighted cone set: directions in the normal's frame (z = normal), weights summing to pi.
    static void coneSet(int count, float apertureRad, glm::vec4* out);
    // Its rings, in the order of the set: the centre cone (0), then the ring (up to 8 cones) or the inner and
    // the outer ring (more).
    static int coneRings(int count);
    static int coneRingOf(int count, int cone);

  private:
    void readCosts(bool listed);  // listed: the trace was spread or adaptive
    void readProbe();
    // What a trace program records besides its images: nothing, the cost counters (SVOGI_COUNT) or one
    // pixel's cones (SVOGI_PROBE).
    enum class TraceRecords { None = 0, Costs = 1, Probe = 2 };
    // The trace for a tree with `steps` levels below its top map (SVOGI_DESCENT_STEPS), with what it records
    // and the settings compiled in (entry side, level blend, quadrant walls); rebuilt when any of these
    // changes.
    gl::Program& traceProgram(int steps, TraceRecords records, const GiSettings& s);
    // A spread trace: swaps this frame's targets with the last's (made at tw x th), decides whether the last
    // frame's can be reprojected, and runs gi/reproject.comp, which lists the pixels the trace must trace.
    void reprojectHistory(const res::GBufferTextures& gbuffer, int tw, int th, const gpu::ConeParams& cone,
                          int treeLevels, const glm::mat4& viewProj, platform::Profiler& profiler);
    // The adaptive trace into diffuse_ and specular_ (w x h): the coarsest grid traced whole, then each finer
    // one refined (gi/refine.comp) and its listed pixels traced, with `program` and the cone settings `c`.
    void traceAdaptive(gl::Program& program, gpu::ConeParams c, int w, int h);
    void ensureTraceList(std::size_t pixels);  // room for this many entries
    void resetTraceList();                     // empty, and bound
    void dispatchTraceList();                  // one group per kTraceGroupSize^2 listed pixels

    gl::ProgramRegistry& registry_;
    gl::Program inject_, radianceMipmap_, upsample_, reproject_, fillHoles_, refine_;
    // What a trace program is compiled for, besides what it records.
    struct TraceDefines {
        int steps = 0;
        bool entrySide = false;
        bool levelBlend = false;
        bool quadrantWalls = false;
        int coneRays = 0;
        bool operator==(const TraceDefines&) const = default;
    };
    struct TraceVariant {
        TraceDefines defines;
        std::unique_ptr<gl::Program> program;
    };
    TraceVariant trace_[3];                            // [TraceRecords]
    gl::UniformBlock<gpu::OctreeParams> levelParams_;  // names the level range of each dispatch
    gl::UniformBlock<gpu::InjectParams> injectParams_;
    gl::UniformBlock<gpu::ConeParams> coneParams_;
    gl::Texture diffuse_, specular_;
    gl::Texture halfDiffuse_, halfSpecular_;  // the trace's own targets at half resolution
    const gl::Texture* diffuseOut_ = &diffuse_;
    const gl::Texture* specularOut_ = &specular_;
    // Spread over frames: light and surfaces (gi/reproject.comp) of this frame and the last.
    struct Traced {
        gl::Texture diffuse, specular, surface;
    };
    Traced spread_[2];
    int current_ = 0;
    gl::Buffer traceList_;                      // gpu::TraceList + a pixel per traced pixel
    Traced adaptive_[gpu::kMaxAdaptiveLevels];  // the adaptive trace's grids of every 2nd, 4th, ... pixel
    gl::UniformBlock<gpu::RefineParams> refineParams_;
    gl::Buffer adaptiveCounts_[2];  // the finest grid's list header, copied each frame in turn (the panel)
    int adaptiveCountNext_ = 0;
    std::uint64_t adaptiveCountsWritten_ = 0;
    gl::UniformBlock<gpu::ReprojectParams> reprojectParams_;
    gpu::ConeParams previousCone_{};  // what traced the history: other settings make it stale
    int previousLevels_ = 0;          // and the octree's levels
    glm::mat4 previousViewProj_{1.0f};
    std::uint32_t spreadFrame_ = 0;
    bool historyValid_ = false;
    bool counting_ = false;
    gl::Buffer counts_;
    TraceCosts costs_;
    std::optional<glm::ivec2> probe_;
    std::optional<int> probeCone_;
    std::optional<int> coneRing_;
    gl::Buffer probeRecord_;  // gpu::ProbeRecord
    std::optional<ConeProbe> lastProbe_;
};

}  // namespace svogi::gi
