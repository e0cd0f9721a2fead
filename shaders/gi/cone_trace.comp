// Voxel cone tracing from the G-buffer (Crassin et al. 2011): indirect diffuse from a cosine-weighted set of
// cones over the hemisphere, indirect specular along the reflected direction with an aperture from the
// roughness, and ambient occlusion from the opacity the diffuse cones gather near the surface.
#include "../common/frame.glsl"
#include "../common/brdf.glsl"
#if !defined(SVOGI_ENTRY_SIDE) || !defined(SVOGI_LEVEL_BLEND) || !defined(SVOGI_QUADRANT_WALLS) || \
    !defined(SVOGI_CONE_RAYS)
#error "cone_trace.comp is compiled with SVOGI_ENTRY_SIDE, SVOGI_LEVEL_BLEND, SVOGI_QUADRANT_WALLS and SVOGI_CONE_RAYS (GiPass::traceProgram)"
#endif
#ifdef SVOGI_PROBE
// Before sample.glsl, whose march records the probed cone's steps into it.
layout(std430, binding = kSsboTraceProbe) writeonly buffer ProbeBlock { ProbeRecord probe; };
#endif
#include "sample.glsl"
#include "group_pixel.glsl"

layout(std140, binding = kUboPassExtra) uniform ConeBlock { ConeParams cone; };
layout(binding = kTexGbufAlbedo) uniform sampler2D uAlbedo;
layout(binding = kTexGbufNormal) uniform sampler2D uNormal;
layout(binding = kTexGbufMaterial) uniform sampler2D uMaterial;
layout(binding = kTexGbufDepth) uniform sampler2D uDepth;
layout(rgba16f, binding = kImageDiffuseOut) writeonly uniform image2D uDiffuseOut;
layout(rgba16f, binding = kImageSpecularOut) writeonly uniform image2D uSpecularOut;

layout(std430, binding = kSsboTraceList) readonly buffer TraceListBlock {
    TraceList traceList;
    uint tracePixels[];
};

layout(local_size_x = kTraceGroupSize, local_size_y = kTraceGroupSize) in;

#ifdef SVOGI_COUNT
layout(std430, binding = kSsboTraceCounts) buffer CountBlock { uint traceCounts[2u * kCountSlots]; };
// Adds v to the 64-bit sum in slot (lo, hi): the carry is the wrap of the low word.
void addCount(uint slot, uint v) {
    if (v == 0u) return;
    uint old = atomicAdd(traceCounts[2u * slot], v);
    if (old > 0xFFFFFFFFu - v) atomicAdd(traceCounts[2u * slot + 1u], 1u);
}
void flushCounts(uint firstSlot) {
    for (uint k = 0u; k < kCountKinds; ++k) {
        addCount(firstSlot + k, gCount[k]);
        gCount[k] = 0u;
    }
}
#endif

void main() {
    ivec2 pix = groupPixel(gl_LocalInvocationIndex);
    if (cone.pixelList != 0u) {
        // Spread over frames or adaptive: the pixels gi/reproject.comp or gi/refine.comp listed, dispatched
        // indirectly, one group per kTraceGroupSize^2 entries (contiguous, so that no SIMD lane idles on a
        // pixel not due), in rows of kTraceListRowGroups groups.
        uint group = gl_WorkGroupID.y * kTraceListRowGroups + gl_WorkGroupID.x;
        uint i = group * (kTraceGroupSize * kTraceGroupSize) + gl_LocalInvocationIndex;
        if (i >= traceList.count) return;
        pix = ivec2(tracePixels[i] & 0xFFFFu, tracePixels[i] >> 16);
    } else if (any(greaterThanEqual(pix, imageSize(uDiffuseOut)))) {
        return;
    }
    // At half resolution a traced pixel takes the G-buffer texel at its top-left (gi/upsample.comp knows).
    ivec2 size = textureSize(uDepth, 0);
    ivec2 texel = min(pix * int(cone.pixelScale), size - 1);
    // Traced at half resolution, the light is stored without the surface's albedo and Fresnel, which the
    // upsample applies per full-resolution pixel (so textures stay sharp).
    bool demodulated = cone.pixelScale > 1u;
#ifdef SVOGI_COUNT
    for (uint k = 0u; k < kCountKinds; ++k) gCount[k] = 0u;
    SVOGI_TALLY(kCountFetches, 1);  // the depth
#endif
    float depth = texelFetch(uDepth, texel, 0).r;
    if (depth >= 1.0) {
        imageStore(uDiffuseOut, pix, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(uSpecularOut, pix, vec4(0.0));
        return;
    }
    vec3 p = worldPosition((vec2(texel) + 0.5) / vec2(size), depth);
    vec3 n = normalize(texelFetch(uNormal, texel, 0).xyz);
    vec3 albedo = texelFetch(uAlbedo, texel, 0).rgb;
    vec2 rm = texelFetch(uMaterial, texel, 0).rg;
    vec3 v = normalize(frame.cameraPos - p);
    SVOGI_TALLY(kCountFetches, 3);  // normal, albedo, material

    float leaf = octree.side / float(octree.resolution);
    vec3 origin = p + n * (cone.startOffset * leaf);  // keeps the surface from occluding itself
    float startDist = leaf;

    vec3 t = normalize(cross(n, abs(n.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 b = cross(n, t);

#ifdef SVOGI_PROBE
    bool probed = uvec2(pix) == uvec2(cone.probeX, cone.probeY);
    uint probedSteps = 0u;
#endif
    ConeMarch march = ConeMarch(cone.maxDistance, cone.stepFactor, startDist, cone.aoDistance, cone.stopAtWall != 0u,
                                cone.wallTransmittance, cone.wallMargin, cone.footprint == kFootprintWide,
                                cone.nearField != 0u, cone.clipBehind != 0u, cone.wallFill != 0u);
    vec3 gathered = vec3(0.0);
    float occlusion = 0.0;
    for (uint i = 0u; i < cone.coneCount; ++i) {
        vec4 c = cone.cones[i];
        if (c.w <= 0.0) continue;  // outside the ring asked for (GiPass::setConeRing)
        vec3 dir = normalize(t * c.x + b * c.y + n * c.z);
#ifdef SVOGI_PROBE
        gProbeSteps = probed && i == cone.probeCone;
#endif
#if SVOGI_CONE_RAYS > 0
        ConeResult r = traceConeRays(p, origin, dir, n, cone.aperture, march);
#else
        ConeResult r = traceCone(p, origin, dir, n, cone.aperture, march);
#endif
        gathered += c.w * r.radiance;  // weights sum to pi: cosine-weighted irradiance
        occlusion += c.w * r.aoOcclusion;
#ifdef SVOGI_PROBE
        if (probed) probe.cones[i] = ProbeCone(vec4(dir, c.w), vec4(r.radiance, gProbeAlpha), gProbeMarch);
        if (gProbeSteps) probedSteps = uint(gProbeMarch.z);
        gProbeSteps = false;
#endif
    }
#ifdef SVOGI_COUNT
    addCount(kCountSlotPixels, 1u);
    flushCounts(kCountSlotDiffuse);  // the G-buffer fetches count with the diffuse cones
#endif
    vec3 diffuse = (demodulated ? vec3(1.0) : albedo) / PI * gathered;
    float ao = clamp(1.0 - occlusion / PI, 0.0, 1.0);
    vec3 specular = vec3(0.0);
    if (cone.specular != 0u) {
        vec3 rdir = reflect(-v, n);
        float aperture = clamp(rm.x * rm.x * PI * 0.5, cone.minSpecularAperture, PI * 0.5);
        march.aoDistance = 0.0;
#ifdef SVOGI_PROBE
        gProbeSteps = probed && cone.probeCone == cone.coneCount;
#endif
        ConeResult r = traceCone(p, origin, rdir, n, aperture, march);
        specular = (demodulated ? vec3(1.0) : specularReflectance(albedo, rm.y, n, v)) * r.radiance;
#ifdef SVOGI_PROBE
        if (probed) {
            probe.cones[cone.coneCount] = ProbeCone(vec4(rdir, 1.0), vec4(r.radiance, gProbeAlpha), gProbeMarch);
            probe.specular.a = aperture;
        }
        if (gProbeSteps) probedSteps = uint(gProbeMarch.z);
        gProbeSteps = false;
#endif
    }
#ifdef SVOGI_COUNT
    flushCounts(kCountSlotSpecular);
#endif
#ifdef SVOGI_PROBE
    if (probed) {
        probe.header = uvec4(1u, cone.coneCount, cone.specular != 0u ? 1u : 0u, 0u);
        probe.stepHeader.xy = uvec2(cone.probeCone, probedSteps);
        probe.albedo = vec4(albedo, cone.aperture);
        probe.light = vec4(diffuse, ao);
        probe.specular.rgb = specular;
    }
#endif
    imageStore(uDiffuseOut, pix, vec4(diffuse, ao));
    imageStore(uSpecularOut, pix, vec4(specular, 1.0));
}
