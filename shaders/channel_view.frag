// One G-buffer channel for the viewer's screen (apps/view/ChannelViewPass.h): the floats of an
// RGBA32F AOV image (Output::AovImage) remapped to 8-bit sRGB, exactly as view::channelToDisplay
// (apps/view/ChannelView.h), its CPU twin, maps them. No shading: a value remap only.
//  normal, clearcoat-normal,   n * 0.5 + 0.5
//  anisotropy-direction
//  albedo, emissive, sheen     clamped to [0, 1], sRGB-encoded
//  roughness, metallic         the value as grey
//  position, depth             per channel, from the covered pixels' min to max (channel_range.comp)
//  light-count                 count / (the frame's largest count) through the inferno heat ramp
// Background (alpha 0): dark grey. Alpha is 1 everywhere. Each value is rounded to its byte here, so
// that the RGBA8 target stores the byte channelToDisplay computes.
#include "include/constants.glsl"
layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uLinear;
layout(std430, binding = CHANNEL_RANGE_BINDING) readonly buffer ChannelRange {
    uint rangeLo[3];
    uint rangeHi[3];
    uint rangeCovered;
};
uniform int uChannel;  // render::Aov

layout(location = 0) out vec4 outColor;

const int AOV_POSITION = 0;
const int AOV_NORMAL = 1;
const int AOV_ALBEDO = 2;
const int AOV_EMISSIVE = 6;
const int AOV_DEPTH = 5;
const int AOV_LIGHT_COUNT = 7;
const int AOV_CLEARCOAT_NORMAL = 9;
const int AOV_SHEEN = 10;
const int AOV_ANISOTROPY_DIRECTION = 13;
const float BACKGROUND = 32.0;

// matplotlib's inferno sampled at t = 0, 0.1, ..., 1, as 8-bit sRGB (view::heatRamp's table).
const vec3 INFERNO[11] = vec3[11](vec3(0, 0, 4), vec3(22, 11, 57), vec3(66, 10, 104), vec3(106, 23, 110),
                                  vec3(147, 38, 103), vec3(188, 55, 84), vec3(221, 81, 58), vec3(243, 120, 25),
                                  vec3(252, 165, 10), vec3(246, 215, 70), vec3(252, 255, 164));

float fromKey(uint key) {
    return uintBitsToFloat((key & 0x80000000u) != 0u ? key & 0x7fffffffu : ~key);
}

// Bytes (0..255) as round-half-up of the value, std::lround's rounding of a value >= 0.
float toByte(float value) {
    return floor(clamp(value, 0.0, 1.0) * 255.0 + 0.5);
}

float srgbEncode(float linear) {
    linear = clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1.0 / 2.4) - 0.055;
}

vec3 heatRamp(float t) {
    float x = clamp(isnan(t) || isinf(t) ? 0.0 : t, 0.0, 1.0) * 10.0;
    int i = min(int(x), 9);
    float f = x - float(i);
    vec3 a = INFERNO[i], b = INFERNO[i + 1];
    return floor(a + (b - a) * f + 0.5);
}

void main() {
    vec4 value = texelFetch(uLinear, ivec2(gl_FragCoord.xy), 0);
    if (value.a == 0.0) {
        outColor = vec4(vec3(BACKGROUND / 255.0), 1.0);
        return;
    }
    vec3 bytes;
    if (uChannel == AOV_LIGHT_COUNT) {
        // counts are >= 0: the ramp starts at 0 lights, not at the frame's least count
        float most = max(fromKey(rangeHi[0]), 0.0);
        bytes = heatRamp(most > 0.0 ? value.r / most : 0.0);
    } else {
        for (int c = 0; c < 3; ++c) {
            float v = value[c];
            float shown = v;
            if (uChannel == AOV_NORMAL || uChannel == AOV_CLEARCOAT_NORMAL || uChannel == AOV_ANISOTROPY_DIRECTION) {
                shown = v * 0.5 + 0.5;
            } else if (uChannel == AOV_ALBEDO || uChannel == AOV_EMISSIVE || uChannel == AOV_SHEEN) {
                shown = srgbEncode(v);
            } else if (uChannel == AOV_POSITION || uChannel == AOV_DEPTH) {
                float lo = fromKey(rangeLo[c]), hi = fromKey(rangeHi[c]);
                shown = hi > lo ? (v - lo) / (hi - lo) : 0.5;
            }
            bytes[c] = toByte(shown);
        }
    }
    outColor = vec4(bytes / 255.0, 1.0);
}
