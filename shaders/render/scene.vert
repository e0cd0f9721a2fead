// World-space scene vertices (transforms were applied at load) into a view-projection.
#include "../common/frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv;
layout(location = 4) in uint inMaterial;

layout(location = kLocViewProj) uniform mat4 uViewProj;

layout(location = 0) out vec3 vPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec4 vTangent;
layout(location = 3) out vec2 vUv;
layout(location = 4) flat out uint vMaterial;

void main() {
    vPosition = inPosition;
    vNormal = inNormal;
    vTangent = inTangent;
    vUv = inUv;
    vMaterial = inMaterial;
    gl_Position = uViewProj * vec4(inPosition, 1.0);
}
