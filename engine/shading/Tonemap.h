#pragma once
// Exposure and tone mapping: scene-referred linear Rec. 709 radiance -> display-referred linear [0, 1].
// GLSL twins: shaders/include/tonemap.glsl. The sRGB encoding that follows is in ColorSpace.h.

#include "shading/GlslTypes.h"

namespace nacre::shading {

// color * 2^ev: ev stops of exposure compensation (+1 doubles). Not bounded: it precedes a tone mapper.
vec3 applyExposure(vec3 color, float ev);

// Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral): hue-preserving; subtracts a small
// offset (PBR_NEUTRAL_OFFSET for all but very dark colors), is the identity below
// PBR_NEUTRAL_START_COMPRESSION and compresses the peak channel above, desaturating towards white.
// Input clamped to [0, MAX_TONEMAP_INPUT]: Inf and huge values give finite results in [0, 1].
vec3 tonemapPbrNeutral(vec3 color);

// The ACES filmic fit the glTF Sample Viewer uses (tonemapping.glsl, toneMapACES_Hill; Stephen Hill's
// fit of the ACES RRT + ODT, via MJP's BakingLab ACES.hlsl): sRGB -> AP1 (with the RRT's saturation),
// the rational curve, back to sRGB, clamp to [0, 1]. Input clamped to [0, MAX_TONEMAP_INPUT].
vec3 tonemapAces(vec3 color);
// The Sample Viewer's "ACES Hill exposure boost" variant: tonemapAces(color / 0.6).
vec3 tonemapAcesExposureBoost(vec3 color);

// The rational curve of the Hill fit, per channel.
vec3 acesRrtOdtFit(vec3 color);

} // namespace nacre::shading
