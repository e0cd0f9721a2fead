// The trace spread over frames (GiSettings::spreadFrames): each frame, before the trace, every traced pixel
// records the surface it now holds light for (position and normal). A pixel whose phase of the 2x2 pattern is
// not due takes the previous frame's light from where its surface was in the previous frame's view, when the
// pixel there held the same surface. The pixels due go to the list the trace reads, and so do the others
// (disoccluded, off the previous view) unless reproject.fillHoles says to leave them to gi/fill_holes.comp,
// which takes their light from this frame's traced neighbours: a camera that moves then costs no more than
// a still one. With a still camera a pixel finds its own last value, so after spreadFrames frames every pixel
// holds a trace of the current view: the full trace, exactly.
#include "../common/frame.glsl"
#include "surface.glsl"
#include "trace_list.glsl"
#include "group_pixel.glsl"

layout(std140, binding = kUboPassExtra) uniform ReprojectBlock { ReprojectParams reproject; };
layout(binding = kTexGbufNormal) uniform sampler2D uNormal;
layout(binding = kTexGbufDepth) uniform sampler2D uDepth;
layout(rgba16f, binding = kImageDiffuseOut) writeonly uniform image2D uDiffuseOut;
layout(rgba16f, binding = kImageSpecularOut) writeonly uniform image2D uSpecularOut;
layout(rgba16f, binding = kImageDiffuseIn) readonly uniform image2D uDiffusePrevious;
layout(rgba16f, binding = kImageSpecularIn) readonly uniform image2D uSpecularPrevious;
layout(rgba32ui, binding = kImageSurfaceOut) writeonly uniform uimage2D uSurfaceOut;
layout(rgba32ui, binding = kImageSurfaceIn) readonly uniform uimage2D uSurfacePrevious;

layout(local_size_x = kTraceGroupSize, local_size_y = kTraceGroupSize) in;

// The pattern's phases 0..3; a checkerboard for two frames (phases 0 and 2 share a colour).
uint patternIndex(ivec2 pix) {
    return uint((pix.x ^ pix.y) & 1) | (uint(pix.y & 1) << 1);
}

// The previous frame's light for surface point p (normal n), or false when its pixel there held another.
bool reprojected(vec3 p, vec3 n, ivec2 size, ivec2 traced, out ivec2 previous) {
    previous = ivec2(0);
    vec4 clip = reproject.previousViewProj * vec4(p, 1.0);
    if (clip.w <= 0.0) return false;
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) return false;
    // Traced pixel t holds G-buffer texel t * scale (its top-left), as in cone_trace.comp.
    previous = min(ivec2(uv * vec2(size)) / int(reproject.pixelScale), traced - 1);
    uvec4 s = imageLoad(uSurfacePrevious, previous);
    if (s.w == kNoSurface) return false;
    vec3 q = surfacePosition(s);
    vec3 m = surfaceNormal(s);
    // The same surface: close to p's plane, a few traced pixels from p at most, facing the same way (the
    // tolerances scale with the distance, as a pixel's footprint does).
    float d = distance(p, frame.cameraPos);
    return abs(dot(q - p, n)) < 0.01 * d && distance(q, p) < 0.03 * d && dot(m, n) > 0.9;
}

// Whether pixel pix is traced this frame; the others get their light here. `surface`: it sees no sky.
bool needsTrace(ivec2 pix, ivec2 traced, out bool surface) {
    ivec2 size = textureSize(uDepth, 0);
    ivec2 texel = min(pix * int(reproject.pixelScale), size - 1);
    float depth = texelFetch(uDepth, texel, 0).r;
    surface = depth < 1.0;
    if (!surface) {  // the sky: what the trace writes there, without tracing
        imageStore(uDiffuseOut, pix, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(uSpecularOut, pix, vec4(0.0));
        imageStore(uSurfaceOut, pix, uvec4(0u, 0u, 0u, kNoSurface));
        return false;
    }
    vec3 p = worldPosition((vec2(texel) + 0.5) / vec2(size), depth);
    vec3 n = normalize(texelFetch(uNormal, texel, 0).xyz);
    imageStore(uSurfaceOut, pix, packSurface(p, n));
    bool due = reproject.historyValid == 0u || patternIndex(pix) % reproject.spreadFrames == reproject.phase;
    ivec2 previous;
    if (!due && reprojected(p, n, size, traced, previous)) {
        imageStore(uDiffuseOut, pix, imageLoad(uDiffusePrevious, previous));
        // A filled hole of the last frame is light like any other now (alpha 1: a source for the fill).
        imageStore(uSpecularOut, pix, vec4(imageLoad(uSpecularPrevious, previous).rgb, 1.0));
        return false;
    }
    if (!due && reproject.fillHoles != 0u) {  // gi/fill_holes.comp fills it after the trace
        imageStore(uDiffuseOut, pix, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(uSpecularOut, pix, vec4(0.0, 0.0, 0.0, kHoleMarker));
        return false;
    }
    return true;
}

void main() {
    ivec2 pix = groupPixel(gl_LocalInvocationIndex);  // lists the pixels to trace in 2 x 4 blocks
    ivec2 traced = imageSize(uDiffuseOut);
    bool surface = false;
    bool listed = all(lessThan(pix, traced)) && needsTrace(pix, traced, surface);
    listForTrace(listed, surface, pix);
}
