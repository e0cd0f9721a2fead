// HDR to display: exposure and a tone curve for radiance views (SVOGI_TONE_MAPPED, from the view table in
// engine/frame/View.h), plain encodings for data views.
#include "../shared/interop.h"

layout(binding = kTexHdr) uniform sampler2D uHdr;
layout(std140, binding = kUboPass) uniform PassBlock { ToneMapParams pass; };

layout(location = 0) out vec4 outColor;

vec3 linearToSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

vec3 aces(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

void main() {
    vec3 c = texelFetch(uHdr, ivec2(gl_FragCoord.xy), 0).rgb;
#if SVOGI_TONE_MAPPED
    c *= pass.exposure;
    if (pass.toneOperator == kToneReinhard) c = c / (1.0 + c);
    else if (pass.toneOperator == kToneAces) c = aces(c);
    outColor = vec4(linearToSrgb(c), 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_NORMAL
    outColor = vec4(c * 0.5 + 0.5, 1.0);
#elif SVOGI_VIEW == SVOGI_VIEW_DEPTH
    outColor = vec4(vec3(c.r > 0.0 ? pass.depthScale / (pass.depthScale + c.r) : 0.0), 1.0);
#else
    outColor = vec4(linearToSrgb(c), 1.0);  // the other data views (albedo, ao, voxels, fragments) as they are
#endif
}
