// Per-frame constants (camera, sun, shadow map) as laid out in shared/interop.h.
#include "../shared/interop.h"

layout(std140, binding = kUboFrame) uniform FrameBlock { FrameUniforms frame; };

const float PI = 3.14159265358979;

// The world position seen at screen uv (0..1) with depth-buffer value `depth`.
vec3 worldPosition(vec2 uv, float depth) {
    vec4 p = frame.invViewProj * vec4(vec3(uv, depth) * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}
