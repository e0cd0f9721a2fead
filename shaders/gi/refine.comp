// The adaptive trace (GiSettings::sampling = adaptive), one level of it: the light of a grid twice as fine
// from a coarse grid that was traced (or refined) before. Coarse pixel c holds the G-buffer texel
// c * 2 * fineScale, fine pixel f the texel f * fineScale, so a fine pixel lies on a coarse one (both
// coordinates even: it takes that light) or halfway between two or four of them. There it takes their mean
// where they agree (each on this pixel's surface, facing its way; their light within the tolerance of their
// mean) and is listed for the trace where they do not: the light is interpolated only where it is smooth, and
// traced at every edge, contact and change of material.
#include "../common/frame.glsl"
#include "../common/brdf.glsl"
#include "trace_list.glsl"
#include "group_pixel.glsl"

layout(std140, binding = kUboPassExtra) uniform RefineBlock { RefineParams refine; };
layout(binding = kTexGbufAlbedo) uniform sampler2D uAlbedo;
layout(binding = kTexGbufNormal) uniform sampler2D uNormal;
layout(binding = kTexGbufMaterial) uniform sampler2D uMaterial;
layout(binding = kTexGbufDepth) uniform sampler2D uDepth;
layout(rgba16f, binding = kImageDiffuseOut) writeonly uniform image2D uDiffuseOut;
layout(rgba16f, binding = kImageSpecularOut) writeonly uniform image2D uSpecularOut;
layout(rgba16f, binding = kImageDiffuseIn) readonly uniform image2D uCoarseDiffuse;
layout(rgba16f, binding = kImageSpecularIn) readonly uniform image2D uCoarseSpecular;

layout(local_size_x = kTraceGroupSize, local_size_y = kTraceGroupSize) in;

// The light as the final image holds it: the trace stores the coarse levels without albedo and Fresnel.
void store(ivec2 pix, ivec2 texel, vec3 p, vec3 n, vec4 diffuse, vec3 specular) {
    if (refine.modulate != 0u) {
        vec3 albedo = texelFetch(uAlbedo, texel, 0).rgb;
        float metallic = texelFetch(uMaterial, texel, 0).g;
        diffuse.rgb *= albedo;
        specular *= specularReflectance(albedo, metallic, n, normalize(frame.cameraPos - p));
    }
    imageStore(uDiffuseOut, pix, diffuse);
    imageStore(uSpecularOut, pix, vec4(specular, 1.0));
}

// How far a neighbour's light is from the neighbours' mean, against that mean (L1 over the channels).
float departure(vec3 value, vec3 mean) {
    vec3 d = abs(value - mean);
    return d.r + d.g + d.b;
}

// Whether fine pixel pix is traced; the others get their light here. `surface`: it sees no sky.
bool needsTrace(ivec2 pix, out bool surface) {
    ivec2 gbufSize = textureSize(uDepth, 0);
    int fineScale = int(refine.fineScale);
    ivec2 texel = min(pix * fineScale, gbufSize - 1);
    float depth = texelFetch(uDepth, texel, 0).r;
    surface = depth < 1.0;
    if (!surface) {  // the sky: what the trace writes there
        imageStore(uDiffuseOut, pix, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(uSpecularOut, pix, vec4(0.0));
        return false;
    }
    vec3 p = worldPosition((vec2(texel) + 0.5) / vec2(gbufSize), depth);
    vec3 n = normalize(texelFetch(uNormal, texel, 0).xyz);
    ivec2 coarseSize = imageSize(uCoarseDiffuse);
    ivec2 lo = pix >> 1, odd = pix & 1;
    if (odd == ivec2(0)) {  // traced there
        store(pix, texel, p, n, imageLoad(uCoarseDiffuse, lo), imageLoad(uCoarseSpecular, lo).rgb);
        return false;
    }
    // Between coarse pixels lo and lo + odd along each axis; one past the coarse grid's edge: trace it.
    if (any(greaterThanEqual(lo + odd, coarseSize))) {
        return true;
    }
    float roughness = texelFetch(uMaterial, texel, 0).r;
    vec4 diffuse[4];
    vec3 specular[4];
    int count = 0;
    bool agree = true;
    float meanDepth = 0.0, span = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 o = ivec2(i & 1, i >> 1);
        if (any(greaterThan(o, odd))) continue;  // on a coarse row or column: two neighbours, not four
        ivec2 c = lo + o;
        ivec2 t = min(c * 2 * fineScale, gbufSize - 1);
        float dc = texelFetch(uDepth, t, 0).r;
        if (dc >= 1.0) {
            agree = false;
            break;
        }
        vec3 nq = normalize(texelFetch(uNormal, t, 0).xyz);
        // Facing the pixel's way within kRefineNormalCos, with its specular aperture (roughness) within
        // kRefineRoughness.
        if (dot(nq, n) < kRefineNormalCos || abs(texelFetch(uMaterial, t, 0).r - roughness) > kRefineRoughness) {
            agree = false;
            break;
        }
        meanDepth += dc;
        span = max(span, distance(worldPosition((vec2(t) + 0.5) / vec2(gbufSize), dc), p));
        diffuse[count] = imageLoad(uCoarseDiffuse, c);
        specular[count] = imageLoad(uCoarseSpecular, c).rgb;
        ++count;
    }
    // On one plane with them: the depth buffer is affine in screen space across a plane, so the neighbours'
    // mean depth (the pixel lies at their centre) puts the pixel where it is; an edge or a step does not.
    // (The shading normal cannot say this: normal maps tilt it off the geometry's plane.)
    if (agree) {
        vec3 predicted = worldPosition((vec2(texel) + 0.5) / vec2(gbufSize), meanDepth / float(count));
        agree = distance(predicted, p) <= kRefinePlaneSlope * span;
    }
    if (agree) {
        vec4 meanDiffuse = vec4(0.0);
        vec3 meanSpecular = vec3(0.0);
        for (int i = 0; i < count; ++i) {
            meanDiffuse += diffuse[i];
            meanSpecular += specular[i];
        }
        meanDiffuse /= float(count);
        meanSpecular /= float(count);
        float light = meanDiffuse.r + meanDiffuse.g + meanDiffuse.b + meanSpecular.r + meanSpecular.g +
                      meanSpecular.b;
        for (int i = 0; i < count && agree; ++i) {
            float off = departure(diffuse[i].rgb, meanDiffuse.rgb) + departure(specular[i], meanSpecular);
            agree = off <= refine.tolerance * light && abs(diffuse[i].a - meanDiffuse.a) <= refine.tolerance;
        }
        if (agree) {
            store(pix, texel, p, n, meanDiffuse, meanSpecular);
            return false;
        }
    }
    return true;
}

void main() {
    ivec2 pix = groupPixel(gl_LocalInvocationIndex);  // lists the pixels to trace in 2 x 4 blocks
    bool surface = false;
    bool listed = all(lessThan(pix, imageSize(uDiffuseOut))) && needsTrace(pix, surface);
    listForTrace(listed, surface && refine.modulate != 0u, pix);  // only the image's count is read
}
