// Irradiance from the sun (through its shadow map) and from point and spot lights (KHR_lights_punctual).
#include "frame.glsl"

layout(std430, binding = kSsboLights) readonly buffer LightBlock { GpuLight lights[]; };
layout(binding = kTexShadowMap) uniform sampler2DShadow uShadowMap;

// Fraction of the sun that reaches p: normal-offset lookup, PCF over (2r+1)^2 bilinear comparison taps.
float sunVisibility(vec3 p, vec3 geomNormal) {
    vec3 sunDir = frame.sunDirection;
    float cosTheta = clamp(dot(geomNormal, -sunDir), 0.0, 1.0);
    float texel = frame.shadowTexelWorld;
    // Offset along the normal, growing as the surface turns away from the sun (where acne starts).
    vec3 offsetP = p + geomNormal * (texel * frame.shadowNormalOffset * (1.0 - 0.5 * cosTheta));
    vec4 c = frame.sunShadow * vec4(offsetP, 1.0);
    vec3 s = c.xyz / c.w * 0.5 + 0.5;
    if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
    float r = frame.shadowPcfRadius;
    vec2 size = vec2(textureSize(uShadowMap, 0));
    float sum = 0.0, count = 0.0;
    for (float y = -r; y <= r; y += 1.0)
        for (float x = -r; x <= r; x += 1.0) {
            sum += texture(uShadowMap, vec3(s.xy + vec2(x, y) / size, s.z - frame.shadowDepthBias));
            count += 1.0;
        }
    return sum / count;
}

// Irradiance (per unit of cos on the caller's side) and direction to a punctual light.
vec3 punctualIrradiance(GpuLight L, vec3 p, out vec3 toLight) {
    vec3 d = L.position - p;
    float dist2 = max(dot(d, d), 1e-8);
    float dist = sqrt(dist2);
    toLight = d / dist;
    float attenuation = 1.0 / dist2;
    float range = L.range;
    if (range > 0.0) {
        float q = dist / range;
        attenuation *= pow(clamp(1.0 - q * q * q * q, 0.0, 1.0), 2.0);
    }
    if (L.type == kLightSpot) {
        float cd = dot(L.direction, -toLight);
        float s = clamp(cd * L.spotScale + L.spotOffset, 0.0, 1.0);
        attenuation *= s * s;
    }
    return L.radiant * attenuation;
}
