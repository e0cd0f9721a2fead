// Half-resolution indirect light to full resolution: each pixel blends the 4 nearest traced pixels
// bilinearly, weighted by how well each one's surface (the G-buffer texel it was traced from) matches this
// pixel's, by normal and by distance from this pixel's tangent plane, so that light does not bleed across
// depth and normal edges. Then it applies the pixel's own albedo and Fresnel (the trace stored them out).
#include "../common/frame.glsl"
#include "../common/brdf.glsl"

layout(binding = kTexGbufAlbedo) uniform sampler2D uAlbedo;
layout(binding = kTexGbufNormal) uniform sampler2D uNormal;
layout(binding = kTexGbufMaterial) uniform sampler2D uMaterial;
layout(binding = kTexGbufDepth) uniform sampler2D uDepth;
layout(rgba16f, binding = kImageDiffuseOut) writeonly uniform image2D uDiffuseOut;
layout(rgba16f, binding = kImageSpecularOut) writeonly uniform image2D uSpecularOut;
layout(rgba16f, binding = kImageDiffuseIn) readonly uniform image2D uHalfDiffuse;
layout(rgba16f, binding = kImageSpecularIn) readonly uniform image2D uHalfSpecular;

layout(local_size_x = kTraceGroupSize, local_size_y = kTraceGroupSize) in;

vec3 texelPosition(ivec2 texel, ivec2 size) {
    return worldPosition((vec2(texel) + 0.5) / vec2(size), texelFetch(uDepth, texel, 0).r);
}

void main() {
    ivec2 pix = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uDiffuseOut);
    if (any(greaterThanEqual(pix, size))) return;
    if (texelFetch(uDepth, pix, 0).r >= 1.0) {
        imageStore(uDiffuseOut, pix, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(uSpecularOut, pix, vec4(0.0));
        return;
    }
    ivec2 halfSize = imageSize(uHalfDiffuse);
    vec3 p = texelPosition(pix, size);
    vec3 n = normalize(texelFetch(uNormal, pix, 0).xyz);
    float footprint = 0.02 * distance(p, frame.cameraPos);  // plane distance that still counts as the same
    // Traced pixel t sits on G-buffer texel 2t: this pixel's centre in traced-pixel units.
    vec2 h = (vec2(pix) + 0.5) * 0.5 - 0.25;
    ivec2 base = ivec2(floor(h));
    vec2 f = h - vec2(base);
    vec4 diffuse = vec4(0.0), specular = vec4(0.0);
    float total = 0.0, bestMatch = -1.0;
    vec4 bestDiffuse = vec4(0.0, 0.0, 0.0, 1.0), bestSpecular = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
        ivec2 o = ivec2(i & 1, i >> 1);
        ivec2 t = clamp(base + o, ivec2(0), halfSize - 1);
        ivec2 texel = min(2 * t, size - 1);
        if (texelFetch(uDepth, texel, 0).r >= 1.0) continue;
        vec3 nt = normalize(texelFetch(uNormal, texel, 0).xyz);
        float plane = abs(dot(texelPosition(texel, size) - p, n));
        float match = pow(max(dot(nt, n), 0.0), 8.0) * exp(-plane / footprint);
        vec2 b = mix(1.0 - f, f, vec2(o));
        float w = b.x * b.y * match;
        vec4 d = imageLoad(uHalfDiffuse, t), s = imageLoad(uHalfSpecular, t);
        diffuse += w * d;
        specular += w * s;
        total += w;
        if (match > bestMatch) {
            bestMatch = match;
            bestDiffuse = d;
            bestSpecular = s;
        }
    }
    // No neighbour on this surface (a thin feature or an edge): the closest match rather than nothing.
    if (total > 1e-4) {
        diffuse /= total;
        specular /= total;
    } else {
        diffuse = bestDiffuse;
        specular = bestSpecular;
    }
    vec3 albedo = texelFetch(uAlbedo, pix, 0).rgb;
    vec2 rm = texelFetch(uMaterial, pix, 0).rg;
    vec3 v = normalize(frame.cameraPos - p);
    imageStore(uDiffuseOut, pix, vec4(albedo * diffuse.rgb, diffuse.a));
    imageStore(uSpecularOut, pix, vec4(specularReflectance(albedo, rm.y, n, v) * specular.rgb, 1.0));
}
