#include "shading/ColorSpace.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/tonemap.glsl.

float linearToSrgbChannel(float c) {
    c = clamp(c, 0.0f, 1.0f);
    return c <= SRGB_LINEAR_THRESHOLD ? SRGB_LINEAR_SLOPE * c
                                      : (1.0f + SRGB_OFFSET) * pow(c, 1.0f / SRGB_GAMMA) - SRGB_OFFSET;
}

vec3 linearToSrgb(vec3 color) {
    return vec3(linearToSrgbChannel(color.x), linearToSrgbChannel(color.y), linearToSrgbChannel(color.z));
}

float srgbToLinearChannel(float c) {
    c = clamp(c, 0.0f, 1.0f);
    return c <= SRGB_ENCODED_THRESHOLD ? c / SRGB_LINEAR_SLOPE
                                       : pow((c + SRGB_OFFSET) / (1.0f + SRGB_OFFSET), SRGB_GAMMA);
}

vec3 srgbToLinear(vec3 color) {
    return vec3(srgbToLinearChannel(color.x), srgbToLinearChannel(color.y), srgbToLinearChannel(color.z));
}

} // namespace nacre::shading
