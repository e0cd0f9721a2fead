// Buffer layouts, binding points and bit fields shared by C++ and GLSL.
// Included by C++ (engine/) and by shaders (through the loader's #include). Keep to the common subset of both
// languages: no bool in GPU structs, vec4-aligned members in UBOs (std140) and SSBOs (std430).
#ifndef SVOGI_INTEROP_H
#define SVOGI_INTEROP_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace svogi::gpu {
using uint = std::uint32_t;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#define SVOGI_CONST(type, name, value) inline constexpr type name = value
#else
#define SVOGI_CONST(type, name, value) const type name = value
#endif

// ---- binding points ------------------------------------------------------------------------------------
SVOGI_CONST(uint, kUboFrame, 0u);
SVOGI_CONST(uint, kUboPass, 1u);

SVOGI_CONST(uint, kSsboMaterials, 0u);
SVOGI_CONST(uint, kSsboLights, 1u);
SVOGI_CONST(uint, kSsboFragments, 2u);
SVOGI_CONST(uint, kSsboCounters, 3u);
SVOGI_CONST(uint, kSsboNodeChild, 4u);
SVOGI_CONST(uint, kSsboNodeRadiance, 5u);
SVOGI_CONST(uint, kSsboLeafAccum, 6u);
SVOGI_CONST(uint, kSsboLevelInfo, 7u);
SVOGI_CONST(uint, kSsboIndirect, 8u);
SVOGI_CONST(uint, kSsboDebugOut, 9u);
SVOGI_CONST(uint, kSsboNodeAlbedo, 10u);
SVOGI_CONST(uint, kSsboNodeNormal, 11u);

SVOGI_CONST(uint, kTexBaseColorArray, 0u);  // sRGB layers: base colour, emissive
SVOGI_CONST(uint, kTexLinearArray, 1u);     // linear layers: normal, metallic-roughness
SVOGI_CONST(uint, kTexShadowMap, 2u);
SVOGI_CONST(uint, kTexGbufAlbedo, 3u);
SVOGI_CONST(uint, kTexGbufNormal, 4u);
SVOGI_CONST(uint, kTexGbufMaterial, 5u);
SVOGI_CONST(uint, kTexGbufEmission, 6u);
SVOGI_CONST(uint, kTexGbufDepth, 7u);
SVOGI_CONST(uint, kTexHdr, 8u);
SVOGI_CONST(uint, kTexIndirect, 9u);
SVOGI_CONST(uint, kTexSpotShadows, 10u);

// ---- materials -----------------------------------------------------------------------------------------
SVOGI_CONST(uint, kAlphaOpaque, 0u);
SVOGI_CONST(uint, kAlphaMask, 1u);
SVOGI_CONST(uint, kAlphaBlend, 2u);  // drawn as opaque: the deferred renderer has no transparency

SVOGI_CONST(uint, kWrapRepeat, 0u);
SVOGI_CONST(uint, kWrapClamp, 1u);
SVOGI_CONST(uint, kWrapMirror, 2u);

// Texture slots inside GpuMaterial.layers / wrap bit fields (2 bits S, 2 bits T per slot).
SVOGI_CONST(uint, kSlotBaseColor, 0u);
SVOGI_CONST(uint, kSlotMetallicRoughness, 1u);
SVOGI_CONST(uint, kSlotNormal, 2u);
SVOGI_CONST(uint, kSlotEmissive, 3u);

struct GpuMaterial {
    vec4 baseColorFactor;  // linear RGBA
    vec4 emissive;         // rgb: emissiveFactor * emissiveStrength (radiance), a: unused
    vec4 params;           // x metallic, y roughness, z alpha cutoff, w normal scale
    ivec4 layers;          // texture array layer per slot, -1 when absent
    uvec4 flags;           // x alpha mode, y double-sided, z wrap bits (4 bits per slot), w unused
};

// ---- lights --------------------------------------------------------------------------------------------
SVOGI_CONST(uint, kLightDirectional, 0u);
SVOGI_CONST(uint, kLightPoint, 1u);
SVOGI_CONST(uint, kLightSpot, 2u);

struct GpuLight {
    vec4 position;   // xyz world position, w range (0 = infinite)
    vec4 direction;  // xyz direction the light travels, w type
    vec4 radiant;    // rgb colour * intensity (lux for directional, candela for point and spot)
    vec4 spot;       // x light-angle scale, y light-angle offset (KHR_lights_punctual), z shadow layer (-1 none)
};

// ---- views: compiled into the lighting and tone-map shaders as SVOGI_VIEW --------------------------
#define SVOGI_VIEW_FINAL 0
#define SVOGI_VIEW_ALBEDO 1
#define SVOGI_VIEW_NORMAL 2
#define SVOGI_VIEW_DEPTH 3
#define SVOGI_VIEW_DIRECT_DIFFUSE 4
#define SVOGI_VIEW_INDIRECT_DIFFUSE 5
#define SVOGI_VIEW_INDIRECT_SPECULAR 6
#define SVOGI_VIEW_AO 7
#define SVOGI_VIEW_VOXELS 8

// ---- per-frame constants -------------------------------------------------------------------------------
struct FrameUniforms {
    mat4 view;
    mat4 proj;
    mat4 viewProj;
    mat4 invViewProj;
    mat4 sunShadow;        // world -> shadow map clip space
    vec4 cameraPos;        // xyz eye
    vec4 sunDirection;     // xyz direction sunlight travels, w 1 when there is a sun
    vec4 sunIlluminance;   // rgb illuminance E * colour (lux)
    vec4 viewport;         // width, height, 1/width, 1/height
    vec4 shadowParams;     // x texel size in world units, y PCF radius in texels, z normal offset, w depth bias
    uvec4 counts;          // x punctual light count (point + spot), y frame index, z spot shadow count
};

// ---- per-pass parameters (UBO kUboPass) ------------------------------------------------------------
struct LightingParams {
    vec4 sky;        // rgb background radiance (final view)
    vec4 indirect;   // x enabled (0/1), y diffuse strength, z specular strength, w AO strength
};

struct ToneMapParams {
    vec4 params;  // x exposure multiplier, y operator (0 none, 1 Reinhard, 2 ACES), z depth scale (m)
};

#ifdef __cplusplus
static_assert(sizeof(GpuMaterial) == 80);
static_assert(sizeof(GpuLight) == 64);
static_assert(sizeof(FrameUniforms) == 5 * 64 + 6 * 16);
}  // namespace svogi::gpu
#endif

#endif
