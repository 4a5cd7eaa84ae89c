// The display transform, shared by the deferred lighting pass (lighting.frag) and the forward path
// (gbuffer.frag with FORWARD). OUTPUT_DISPLAY: linear radiance -> exposure 2^EV, tone mapping, then
// the sRGB transfer function (the 8-bit sRGB target's store); otherwise linear radiance, clamped to MAX_RADIANCE.
#ifndef NACRE_DISPLAY_GLSL
#define NACRE_DISPLAY_GLSL

#ifndef NACRE_CONSTANTS_GLSL
#define NACRE_CONSTANTS_GLSL
#include "include/constants.glsl"
#endif
#ifdef OUTPUT_DISPLAY
#include "include/tonemap.glsl"
uniform float uExposureEv;
uniform int uTonemap;  // TONEMAP_NONE (clamp), TONEMAP_PBR_NEUTRAL, TONEMAP_ACES
#endif

vec4 display(vec3 radiance) {
#ifdef OUTPUT_DISPLAY
    vec3 color = applyExposure(radiance, uExposureEv);
    if (uTonemap == TONEMAP_PBR_NEUTRAL) color = tonemapPbrNeutral(color);
    else if (uTonemap == TONEMAP_ACES) color = tonemapAces(color);
    // The display target is SRGB8_ALPHA8 written with GL_FRAMEBUFFER_SRGB: the store applies the sRGB
    // curve (linearToSrgb's twin within one 8-bit step; engine/render/GBuffer.h).
    return vec4(clamp(color, 0.0, 1.0), 1.0);
#else
    return vec4(min(radiance, vec3(MAX_RADIANCE)), 1.0);
#endif
}

#endif  // NACRE_DISPLAY_GLSL
