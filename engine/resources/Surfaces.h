#pragma once
// What one pass hands the next, as read-only views of textures it owns: the G-buffer and the sun's shadow
// map. The frame (engine/frame/) passes them from the pass that writes them to the passes that read them;
// they own nothing and are valid until the writer redraws or resizes its targets.
#include <glm/glm.hpp>

#include "gl/Objects.h"
#include "shared/interop.h"

namespace svogi::res {

struct GBufferTextures {
    const gl::Texture* albedo = nullptr;    // sRGB8: base colour
    const gl::Texture* normal = nullptr;    // RGBA16F: shading normal
    const gl::Texture* material = nullptr;  // RGBA8: roughness, metallic
    const gl::Texture* emission = nullptr;  // RGBA16F: emitted radiance
    const gl::Texture* depth = nullptr;     // DEPTH32F
    int width = 0, height = 0;

    // Binds the textures at the kTexGbuf* units, unfiltered (shaders read them with texelFetch).
    void bindForReading() const {
        albedo->bind(gpu::kTexGbufAlbedo);
        normal->bind(gpu::kTexGbufNormal);
        material->bind(gpu::kTexGbufMaterial);
        emission->bind(gpu::kTexGbufEmission);
        depth->bind(gpu::kTexGbufDepth);
        for (GLuint u : {gpu::kTexGbufAlbedo, gpu::kTexGbufNormal, gpu::kTexGbufMaterial,
                         gpu::kTexGbufEmission, gpu::kTexGbufDepth})
            glBindSampler(u, 0);
    }
};

struct ShadowMap {
    const gl::Texture* map = nullptr;      // depth, compared through `sampler`
    const gl::Sampler* sampler = nullptr;  // comparison sampler for PCF
    glm::mat4 worldToClip{1.0f};           // world -> shadow-map clip space
    float texelWorldSize = 0.0f;           // one texel's side in world units

    void bind() const {
        map->bind(gpu::kTexShadowMap);
        sampler->bind(gpu::kTexShadowMap);
    }
};

}  // namespace svogi::res
