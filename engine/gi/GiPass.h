#pragma once
// Global illumination from the octree, every frame: light injection into the leaves, radiance mipmapped to
// every level, then voxel cone tracing from the G-buffer (indirect diffuse, indirect specular, AO).
#include <glm/glm.hpp>

#include "gl/Objects.h"
#include "gl/Program.h"
#include "gl/UniformBlock.h"
#include "platform/Profiler.h"
#include "resources/OctreeGpu.h"
#include "resources/Surfaces.h"
#include "shared/interop.h"

namespace svogi::gi {

struct GiSettings {
    bool enabled = true;        //!< GI on/off (off: direct light only)
    int coneCount = 6;          //!< diffuse cones over the hemisphere, 1..16
    float apertureDeg = 60.0f;  //!< diffuse cone aperture (full angle), degrees 10..120
    float maxDistance = 0.0f;   //!< how far cones march, world units (0: the octree cube's side)
    float stepFactor = 0.5f;    //!< march step as a fraction of the cone diameter, 0.1..2
    float startOffset = 1.5f;   //!< cone origin off the surface along its normal, in leaf voxels, 0..4
    float aoDistance = 0.0f;    //!< distance over which AO gathers opacity, world (0: 1/8 of the cube side)
    bool specular = true;       //!< trace the specular cone
    bool halfResolution =
        false;  //!< trace at half width and height, upsampled by depth and normal (~4x faster)
    bool wideFootprint = true;  //!< 4 samples across wide cones per step instead of 1 (~2x the trace time)
    bool nearField = true;   //!< probe the first voxel from the surface point itself (light right beside it)
    bool stopAtWall = true;  //!< end each cone just past the first wall its axis meets (less leaking)
    float wallTransmittance = 0.5f;  //!< transmittance along the axis that counts as a wall, 0.01..0.99
    float wallMargin = 1.25f;  //!< how far past the axis' hit the cone may still gather, x distance, 1..4
    float minSpecularApertureDeg = 6.0f;  //!< narrowest specular cone, degrees 1..60
    float diffuseStrength = 1.0f;         //!< indirect diffuse multiplier in the final view, 0..4
    float specularStrength = 1.0f;        //!< indirect specular multiplier in the final view, 0..4
    float aoStrength = 0.5f;              //!< how much AO darkens the indirect terms in the final view, 0..1
    bool sunShadowInjection = true;       //!< inject the sun through its shadow map (off: unshadowed)
    bool punctualShadowInjection = true;  //!< march point/spot light shadows through the octree
    float injectionNormalOffset = 1.0f;   //!< shadow lookup offset off the voxel centre, leaf voxels, 0..3
    void drawUi();
};

class GiPass {
  public:
    explicit GiPass(gl::ProgramRegistry& programs);
    ~GiPass();
    GiSettings settings;

    // Light injection and radiance mipmap into the tree's nodes (needs the frame UBO bound).
    void inject(const res::OctreeGpu& tree, const res::ShadowMap& shadow, platform::Profiler& profiler);
    // Cone tracing for every G-buffer pixel.
    void trace(const res::OctreeGpu& tree, const res::GBufferTextures& gbuffer, platform::Profiler& profiler);

    const gl::Texture& diffuse() const { return diffuse_; }    // rgb indirect diffuse, a AO
    const gl::Texture& specular() const { return specular_; }  // rgb indirect specular
    void drawUi() { settings.drawUi(); }

    // The cosine-weighted cone set: directions in the normal's frame (z = normal), weights summing to pi.
    static void coneSet(int count, float apertureRad, glm::vec4* out);

  private:
    gl::ProgramRegistry& registry_;
    gl::Program inject_, radianceMipmap_, trace_, upsample_;
    gl::UniformBlock<gpu::OctreeParams> levelParams_;  // names the level range of each dispatch
    gl::UniformBlock<gpu::InjectParams> injectParams_;
    gl::UniformBlock<gpu::ConeParams> coneParams_;
    gl::Texture diffuse_, specular_;
    gl::Texture halfDiffuse_, halfSpecular_;  // the trace's own targets at half resolution
};

}  // namespace svogi::gi
