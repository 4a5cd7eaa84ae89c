// Display transform: exposure (2^EV), tone mapping (Khronos PBR Neutral by default, or ACES, or
// none), then the sRGB transfer function into an 8-bit target. The linear HDR target is left as it is
// for EXR output.
#include "include/constants.glsl"
#include "include/tonemap.glsl"

layout(binding = 0) uniform sampler2D uRadiance;
uniform float uExposureEv;
uniform int uTonemap;  // 0 none (clamp), 1 PBR Neutral, 2 ACES

layout(location = 0) out vec4 outColor;

void main() {
    vec3 color = applyExposure(texelFetch(uRadiance, ivec2(gl_FragCoord.xy), 0).rgb, uExposureEv);
    if (uTonemap == TONEMAP_PBR_NEUTRAL) color = tonemapPbrNeutral(color);
    else if (uTonemap == TONEMAP_ACES) color = tonemapAces(color);
    outColor = vec4(linearToSrgb(clamp(color, 0.0, 1.0)), 1.0);
}
