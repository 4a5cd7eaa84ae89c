// The display transform, shared by the deferred lighting pass (lighting.frag) and the forward path
// (gbuffer.frag with FORWARD). OUTPUT_DISPLAY: linear radiance -> exposure 2^EV, tone mapping, then
// the sRGB transfer function (the 8-bit sRGB target's store); otherwise linear radiance, clamped to MAX_RADIANCE.
// The tone mapper is compiled in (DISPLAY_PBR_NEUTRAL, DISPLAY_ACES, neither: clamp), not chosen by a
// uniform: llvmpipe evaluates both sides of a branch on a uniform, so every pixel paid for both curves
// (1.3 ms of the one-light frame at 1280x720, docs/lights.md).
// SCREEN_PASS_INPUTS: the exposure comes from screen_pass.vert as a flat input (screen_pass.vert says why).
#ifndef NACRE_DISPLAY_GLSL
#define NACRE_DISPLAY_GLSL

#ifndef NACRE_CONSTANTS_GLSL
#define NACRE_CONSTANTS_GLSL
#include "include/constants.glsl"
#endif
#ifdef OUTPUT_DISPLAY
#include "include/tonemap.glsl"
#ifdef SCREEN_PASS_INPUTS
flat in float vExposureEv;
#define DISPLAY_EXPOSURE_EV vExposureEv
#else
uniform float uExposureEv;
#define DISPLAY_EXPOSURE_EV uExposureEv
#endif
#endif

// KEEP_RADIANCE (a display frame that keeps its radiance, FrameSettings::keepRadiance): the linear
// radiance goes to a second target at location 1, exactly as a radiance frame writes it.
#ifdef KEEP_RADIANCE
layout(location = 1) out vec4 outRadiance;
#endif

// What a radiance frame writes: linear radiance, clamped to MAX_RADIANCE, coverage 1.
vec4 linearRadiance(vec3 radiance) { return vec4(min(radiance, vec3(MAX_RADIANCE)), 1.0); }

vec4 display(vec3 radiance) {
#ifdef OUTPUT_DISPLAY
    vec3 color = applyExposure(radiance, DISPLAY_EXPOSURE_EV);
#if defined(DISPLAY_PBR_NEUTRAL)
    color = tonemapPbrNeutral(color);
#elif defined(DISPLAY_ACES)
    color = tonemapAces(color);
#endif
    // The display target is SRGB8_ALPHA8 written with GL_FRAMEBUFFER_SRGB: the store applies the sRGB
    // curve (linearToSrgb's twin within one 8-bit step; engine/render/GBuffer.h).
    return vec4(clamp(color, 0.0, 1.0), 1.0);
#else
    return linearRadiance(radiance);
#endif
}

#endif  // NACRE_DISPLAY_GLSL
