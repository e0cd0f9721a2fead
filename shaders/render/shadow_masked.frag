// Shadow-map depth for alpha-masked materials: the same cut-out as the G-buffer.
#include "../common/material.glsl"

layout(location = 3) in vec2 vUv;
layout(location = 4) flat in uint vMaterial;

void main() {
    GpuMaterial m = materials[vMaterial];
    vec4 base = materialBaseColor(m, vUv, dFdx(vUv), dFdy(vUv));
    if (alphaMasked(m, base.a)) discard;
}
