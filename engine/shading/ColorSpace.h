#pragma once
// The sRGB transfer functions, exact piecewise (IEC 61966-2-1:1999): not the pow(x, 1/2.2)
// approximation the glTF Sample Viewer uses, which is off by up to 0.02 in the darks (8-bit codes
// differ by up to 5). GLSL twins: shaders/include/tonemap.glsl.

#include "shading/GlslTypes.h"

namespace nacre::shading {

// OETF: x <= 0.0031308 ? 12.92 x : 1.055 x^(1/2.4) - 0.055, input clamped to [0, 1].
float linearToSrgbChannel(float c);
vec3 linearToSrgb(vec3 color);

// EOTF (inverse): x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055)^2.4, input clamped to [0, 1].
float srgbToLinearChannel(float c);
vec3 srgbToLinear(vec3 color);

} // namespace nacre::shading
