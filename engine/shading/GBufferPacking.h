#pragma once
// The G-buffer's integer words (shaders/include/gbuffer_packing.glsl, docs/pipeline.md): each quantity
// packed at the precision of the float or unorm target it replaced, so that the lighting pass fetches
// one unconverted texel. GLSL twins: shaders/include/gbuffer_packing.glsl, same text.

#include "shading/GlslTypes.h"

namespace nacre::shading {

// Octahedral normal (NormalEncoding.h) in two unorm16 codes.
uint packNormal(vec3 n);
vec3 unpackNormal(uint word);
// The 8-bit sRGB code of a linear value clamped to [0, 1], rounded to the nearest code of the exact
// curve (ColorSpace.h's, evaluated in double), without pow.
uint srgb8Code(float linear);
// Base color sRGB-encoded in three unorm8 codes (srgb8Code), occlusion linear in the fourth; every input
// clamped to [0, 1].
uint packBaseColorOcclusion(vec3 baseColor, float occlusion);
vec4 unpackBaseColorOcclusion(uint word);
// Four unorm16 codes in two words (specular F0 and weight).
uvec2 packUnorm4x16(vec4 v);
vec4 unpackUnorm4x16(uvec2 words);
// Three half floats in two words (emission), v clamped to [0, MAX_EMISSION_GBUFFER].
uvec2 packHalf3(vec3 v);
vec3 unpackHalf3(uvec2 words);

} // namespace nacre::shading
