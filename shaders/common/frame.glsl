// Per-frame constants (camera, sun, shadow map) as laid out in shared/interop.h.
#include "../shared/interop.h"

layout(std140, binding = kUboFrame) uniform FrameBlock { FrameUniforms frame; };

const float PI = 3.14159265358979;
