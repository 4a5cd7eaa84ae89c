#include "shading/GBufferPacking.h"

#include "shading/Constants.h"
#include "shading/NormalEncoding.h"

#include <glm/packing.hpp>

namespace nacre::shading {

using namespace glm;

// The sRGB decode's table, the same literals as gbuffer_packing.glsl's SRGB8_TO_LINEAR.
constexpr float SRGB8_TO_LINEAR[256] = {
#include "../../shaders/include/srgb8_to_linear.inc"
};
// The sRGB encode's decision thresholds, gbuffer_packing.glsl's SRGB8_THRESHOLDS.
constexpr float SRGB8_THRESHOLDS[256] = {
#include "../../shaders/include/srgb8_thresholds.inc"
};

// Each body below is, character for character, the one in shaders/include/gbuffer_packing.glsl.

uint packNormal(vec3 n) {
    return packUnorm2x16(octEncode(n) * 0.5f + 0.5f);
}

vec3 unpackNormal(uint word) {
    return octDecode(unpackUnorm2x16(word) * 2.0f - 1.0f);
}

uint srgb8Code(float linear) {
    float x = clamp(linear, 0.0f, 1.0f);
    float guess = x <= 0.0031308f ? 12.92f * x
                                  : 0.585122381f * sqrt(x) + 0.783140355f * sqrt(sqrt(x)) -
                                        0.368262736f * sqrt(sqrt(sqrt(x)));
    int code = clamp(int(guess * 255.0f + 0.5f), 0, 255);
    if (x >= SRGB8_THRESHOLDS[code])
        code += 1;
    else if (code > 0 && x < SRGB8_THRESHOLDS[code - 1])
        code -= 1;
    return uint(code);
}

uint packBaseColorOcclusion(vec3 baseColor, float occlusion) {
    return srgb8Code(baseColor.x) | (srgb8Code(baseColor.y) << 8u) | (srgb8Code(baseColor.z) << 16u) |
           (packUnorm4x8(vec4(0.0f, 0.0f, 0.0f, occlusion)) & 0xff000000u);
}

vec4 unpackBaseColorOcclusion(uint word) {
    return vec4(SRGB8_TO_LINEAR[word & 255u], SRGB8_TO_LINEAR[(word >> 8u) & 255u],
                SRGB8_TO_LINEAR[(word >> 16u) & 255u], float(word >> 24u) / 255.0f);
}

uvec2 packUnorm4x16(vec4 v) {
    return uvec2(packUnorm2x16(vec2(v.x, v.y)), packUnorm2x16(vec2(v.z, v.w)));
}

vec4 unpackUnorm4x16(uvec2 words) {
    vec2 low = unpackUnorm2x16(words.x);
    vec2 high = unpackUnorm2x16(words.y);
    return vec4(low.x, low.y, high.x, high.y);
}

uvec2 packHalf3(vec3 v) {
    vec3 c = clamp(v, vec3(0.0f), vec3(MAX_EMISSION_GBUFFER));
    return uvec2(packHalf2x16(vec2(c.x, c.y)), packHalf2x16(vec2(c.z, 0.0f)));
}

vec3 unpackHalf3(uvec2 words) {
    vec2 low = unpackHalf2x16(words.x);
    return vec3(low.x, low.y, unpackHalf2x16(words.y).x);
}

} // namespace nacre::shading
