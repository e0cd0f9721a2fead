// G-buffer: albedo, shading normal, roughness/metallic, emission; alpha-masked materials are cut out.
#include "../common/frame.glsl"
#include "../common/material.glsl"

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vTangent;
layout(location = 3) in vec2 vUv;
layout(location = 4) flat in uint vMaterial;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outMaterial;
layout(location = 3) out vec4 outEmission;

void main() {
    GpuMaterial m = materials[vMaterial];
    vec2 dx = dFdx(vUv), dy = dFdy(vUv);
    vec4 base = materialBaseColor(m, vUv, dx, dy);
    if (alphaMasked(m, base.a)) discard;
    if (!gl_FrontFacing && m.doubleSided == 0u) discard;  // single-sided but drawn without culling (masked)

    vec3 n = normalize(vNormal);
    vec3 t = vTangent.xyz - n * dot(n, vTangent.xyz);
    t = dot(t, t) > 1e-12 ? normalize(t) : vec3(1, 0, 0);
    vec3 b = cross(n, t) * (vTangent.w < 0.0 ? -1.0 : 1.0);
    if (!gl_FrontFacing) { n = -n; b = -b; t = -t; }  // double-sided: light the side that is seen
    if (m.layers.z >= 0) {
        vec3 tn = sampleLinear(m, kSlotNormal, m.layers.z, vUv, dx, dy).xyz * 2.0 - 1.0;
        tn.xy *= m.normalScale;
        vec3 mapped = mat3(t, b, n) * tn;
        if (dot(mapped, mapped) > 1e-12) n = normalize(mapped);
    }
    outAlbedo = vec4(base.rgb, 1.0);
    outNormal = vec4(n, 1.0);
    outMaterial = vec4(materialRoughnessMetallic(m, vUv, dx, dy), 0.0, 1.0);
    outEmission = vec4(materialEmission(m, vUv, dx, dy), 1.0);
}
