// Deferred lighting: direct light (sun with shadows, point and spot lights), emission, and the indirect
// light computed by the GI pass. SVOGI_VIEW selects what is written (see shared/interop.h).
#include "../common/frame.glsl"
#include "../common/brdf.glsl"
#include "../common/lights.glsl"

layout(binding = kTexGbufAlbedo) uniform sampler2D uAlbedo;
layout(binding = kTexGbufNormal) uniform sampler2D uNormal;
layout(binding = kTexGbufMaterial) uniform sampler2D uMaterial;
layout(binding = kTexGbufEmission) uniform sampler2D uEmission;
layout(binding = kTexGbufDepth) uniform sampler2D uDepth;
layout(binding = kTexIndirect) uniform sampler2D uIndirect;  // rgb: indirect diffuse radiance, a: AO
layout(binding = kTexIndirectSpecular) uniform sampler2D uIndirectSpecular;

layout(std140, binding = kUboPass) uniform PassBlock { LightingParams pass; };

layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pix = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(uDepth, pix, 0).r;
    if (depth >= 1.0) {  // nothing hit
#if SVOGI_VIEW == SVOGI_VIEW_FINAL
        outColor = vec4(pass.skyRadiance, 1.0);
#else
        outColor = vec4(0.0, 0.0, 0.0, 1.0);
#endif
        return;
    }
    vec3 albedo = texelFetch(uAlbedo, pix, 0).rgb;
    vec3 n = normalize(texelFetch(uNormal, pix, 0).xyz);
    vec2 rm = texelFetch(uMaterial, pix, 0).rg;
    vec3 emission = texelFetch(uEmission, pix, 0).rgb;
    vec3 p = worldPosition(vUv, depth);
    vec3 v = normalize(frame.cameraPos - p);

#if SVOGI_VIEW == SVOGI_VIEW_ALBEDO
    outColor = vec4(albedo, 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_NORMAL
    outColor = vec4(n, 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_DEPTH
    outColor = vec4(vec3(length(frame.cameraPos - p)), 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_INDIRECT_DIFFUSE
    outColor = vec4(pass.indirectEnabled != 0u ? texelFetch(uIndirect, pix, 0).rgb : vec3(0.0), 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_INDIRECT_SPECULAR
    outColor = vec4(pass.indirectEnabled != 0u ? texelFetch(uIndirectSpecular, pix, 0).rgb : vec3(0.0), 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_AO
    outColor = vec4(vec3(pass.indirectEnabled != 0u ? texelFetch(uIndirect, pix, 0).a : 1.0), 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_DIRECT_DIFFUSE || SVOGI_VIEW == SVOGI_VIEW_FINAL
    bool diffuseOnly = SVOGI_VIEW == SVOGI_VIEW_DIRECT_DIFFUSE;
    vec3 color = emission;
    if (frame.sunEnabled != 0u) {
        vec3 l = -frame.sunDirection;
        float nl = dot(n, l);
        if (nl > 0.0) {
            vec3 e = frame.sunIlluminance * nl * sunVisibility(p, n);
            color += e * (diffuseOnly ? albedo / PI : brdf(n, v, l, albedo, rm.x, rm.y));
        }
    }
    for (uint i = 0u; i < frame.punctualLightCount; ++i) {
        vec3 l;
        vec3 e = punctualIrradiance(lights[i], p, l);
        float nl = dot(n, l);
        if (nl > 0.0) color += e * nl * (diffuseOnly ? albedo / PI : brdf(n, v, l, albedo, rm.x, rm.y));
    }
#if SVOGI_VIEW == SVOGI_VIEW_FINAL
    if (pass.indirectEnabled != 0u) {
        vec4 ind = texelFetch(uIndirect, pix, 0);
        float ao = mix(1.0, ind.a, pass.aoStrength);
        color += ao * (pass.diffuseStrength * (1.0 - rm.y) * ind.rgb +
                       pass.specularStrength * texelFetch(uIndirectSpecular, pix, 0).rgb);
    }
#endif
    outColor = vec4(color, 1.0);
#else
    outColor = vec4(1.0, 0.0, 1.0, 1.0);  // unknown view: loud magenta
#endif
}
