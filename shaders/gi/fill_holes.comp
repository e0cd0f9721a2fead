// The trace spread over frames, after the trace: a pixel that gi/reproject.comp could not give its light from
// the last frame (disoccluded, off the last view) and did not list takes it from its neighbours of this frame
// (traced, or reprojected), weighted as gi/upsample.comp weights by how well each one's surface matches its
// own. In a 2x2 pattern the pixel due this frame is one of them. Holes are told by their specular alpha
// (kHoleMarker), which the fill leaves as it is, so that no hole reads another one: the result does not depend
// on the order the pixels are filled in.
#include "../common/frame.glsl"
#include "surface.glsl"

layout(rgba16f, binding = kImageDiffuseOut) uniform image2D uDiffuse;
layout(rgba16f, binding = kImageSpecularOut) uniform image2D uSpecular;
layout(rgba32ui, binding = kImageSurfaceOut) readonly uniform uimage2D uSurface;

layout(local_size_x = kTraceGroupSize, local_size_y = kTraceGroupSize) in;

void main() {
    ivec2 pix = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uDiffuse);
    if (any(greaterThanEqual(pix, size))) return;
    if (imageLoad(uSpecular, pix).a != kHoleMarker) return;
    uvec4 s = imageLoad(uSurface, pix);
    vec3 p = surfacePosition(s), n = surfaceNormal(s);
    float footprint = 0.02 * distance(p, frame.cameraPos);
    vec4 diffuse = vec4(0.0);
    vec3 specular = vec3(0.0);
    float total = 0.0, best = -1.0;
    vec4 bestDiffuse = vec4(0.0, 0.0, 0.0, 1.0);
    vec3 bestSpecular = vec3(0.0);
    for (int k = 0; k < 9; ++k) {
        ivec2 q = pix + ivec2(k % 3 - 1, k / 3 - 1);
        if (k == 4 || any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        vec4 sq = imageLoad(uSpecular, q);
        if (sq.a < 0.5) continue;  // the sky (0) or another hole (kHoleMarker)
        uvec4 t = imageLoad(uSurface, q);
        vec3 nq = surfaceNormal(t);
        float plane = abs(dot(surfacePosition(t) - p, n));
        float match = pow(max(dot(nq, n), 0.0), 8.0) * exp(-plane / footprint);
        vec4 dq = imageLoad(uDiffuse, q);
        diffuse += match * dq;
        specular += match * sq.rgb;
        total += match;
        if (match > best) {
            best = match;
            bestDiffuse = dq;
            bestSpecular = sq.rgb;
        }
    }
    if (total > 1e-4) {
        diffuse /= total;
        specular /= total;
    } else {  // no neighbour on this surface: the closest match (black if none is lit at all)
        diffuse = bestDiffuse;
        specular = bestSpecular;
    }
    imageStore(uDiffuse, pix, diffuse);
    imageStore(uSpecular, pix, vec4(specular, kHoleMarker));
}
