// Material records and texture-array sampling shared by every pass that draws the scene.
#include "../shared/interop.h"

layout(std430, binding = kSsboMaterials) readonly buffer MaterialBlock { GpuMaterial materials[]; };
layout(binding = kTexBaseColorArray) uniform sampler2DArray uSrgbTextures;
layout(binding = kTexLinearArray) uniform sampler2DArray uLinearTextures;

// glTF wrap modes per texture slot (the array's sampler repeats; clamp and mirror are folded in here).
vec2 wrapUv(vec2 uv, uint bits) {
    vec2 r;
    for (int a = 0; a < 2; ++a) {
        uint mode = (bits >> (2 * a)) & 3u;
        float x = uv[a];
        if (mode == kWrapClamp) x = clamp(x, 0.0, 1.0);
        else if (mode == kWrapMirror) { float m = mod(x, 2.0); x = m > 1.0 ? 2.0 - m : m; }
        r[a] = x;
    }
    return r;
}

uint slotWrap(GpuMaterial m, uint slot) { return (m.wrapBits >> (4u * slot)) & 15u; }

// Texture fetch with explicit gradients, so that wrapping does not disturb mip selection.
vec4 sampleSrgb(GpuMaterial m, uint slot, int layer, vec2 uv, vec2 dx, vec2 dy) {
    return textureGrad(uSrgbTextures, vec3(wrapUv(uv, slotWrap(m, slot)), float(layer)), dx, dy);
}
vec4 sampleLinear(GpuMaterial m, uint slot, int layer, vec2 uv, vec2 dx, vec2 dy) {
    return textureGrad(uLinearTextures, vec3(wrapUv(uv, slotWrap(m, slot)), float(layer)), dx, dy);
}

vec4 materialBaseColor(GpuMaterial m, vec2 uv, vec2 dx, vec2 dy) {
    vec4 c = m.baseColorFactor;
    if (m.layers.x >= 0) c *= sampleSrgb(m, kSlotBaseColor, m.layers.x, uv, dx, dy);
    return c;
}

vec3 materialEmission(GpuMaterial m, vec2 uv, vec2 dx, vec2 dy) {
    vec3 e = m.emissive;
    if (m.layers.w >= 0) e *= sampleSrgb(m, kSlotEmissive, m.layers.w, uv, dx, dy).rgb;
    return e;
}

// x roughness, y metallic (glTF: G roughness, B metallic).
vec2 materialRoughnessMetallic(GpuMaterial m, vec2 uv, vec2 dx, vec2 dy) {
    vec2 rm = vec2(m.roughness, m.metallic);
    if (m.layers.y >= 0) rm *= sampleLinear(m, kSlotMetallicRoughness, m.layers.y, uv, dx, dy).gb;
    return rm;
}

bool alphaMasked(GpuMaterial m, float alpha) { return m.alphaMode == kAlphaMask && alpha < m.alphaCutoff; }
