#include "view/ChannelView.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace nacre::view {
namespace {

constexpr std::uint8_t BACKGROUND = 32;

std::uint8_t toByte(float value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

float srgbEncode(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

// matplotlib's inferno (Smith and van der Walt, 2015) sampled at t = 0, 0.1, ..., 1, as 8-bit sRGB.
constexpr std::array<std::array<std::uint8_t, 3>, 11> INFERNO = {{{0, 0, 4},
                                                                  {22, 11, 57},
                                                                  {66, 10, 104},
                                                                  {106, 23, 110},
                                                                  {147, 38, 103},
                                                                  {188, 55, 84},
                                                                  {221, 81, 58},
                                                                  {243, 120, 25},
                                                                  {252, 165, 10},
                                                                  {246, 215, 70},
                                                                  {252, 255, 164}}};

} // namespace

std::array<std::uint8_t, 3> heatRamp(float t) {
    const float x = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 10.0f;
    const int i = std::min(static_cast<int>(x), 9);
    const float f = x - static_cast<float>(i);
    std::array<std::uint8_t, 3> rgb{};
    for (int c = 0; c < 3; ++c) {
        const float a = INFERNO[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
        const float b = INFERNO[static_cast<std::size_t>(i) + 1][static_cast<std::size_t>(c)];
        rgb[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
    }
    return rgb;
}

std::vector<std::uint8_t> channelToDisplay(render::Aov aov, const std::vector<float>& linear, int width,
                                           int height, ChannelRange* range) {
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<std::uint8_t> out(count * 4, BACKGROUND);
    std::array<float, 3> lo{}, hi{};
    lo.fill(std::numeric_limits<float>::max());
    hi.fill(std::numeric_limits<float>::lowest());
    const bool heat = aov == render::Aov::LightCount;
    const bool ranged = aov == render::Aov::Position || aov == render::Aov::Depth || heat;
    if (ranged) {
        for (std::size_t i = 0; i < count; ++i) {
            if (linear[4 * i + 3] == 0.0f) continue;
            for (int c = 0; c < 3; ++c) {
                lo[c] = std::min(lo[c], linear[4 * i + c]);
                hi[c] = std::max(hi[c], linear[4 * i + c]);
            }
        }
    }
    if (heat) { // counts are >= 0: the ramp starts at 0 lights, not at the frame's least count
        lo.fill(0.0f);
        hi.fill(std::max(hi[0], 0.0f));
    }
    if (range) {
        range->ranged = ranged;
        range->lo = lo;
        range->hi = hi;
        if (ranged && hi[0] < lo[0]) range->lo = range->hi = {}; // nothing covered
    }
    for (std::size_t i = 0; i < count; ++i) {
        out[4 * i + 3] = 255;
        if (linear[4 * i + 3] == 0.0f) continue;
        if (heat) {
            const auto rgb = heatRamp(hi[0] > 0.0f ? linear[4 * i] / hi[0] : 0.0f);
            std::copy(rgb.begin(), rgb.end(), out.begin() + static_cast<std::ptrdiff_t>(4 * i));
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            const float v = linear[4 * i + c];
            float shown = v;
            switch (aov) {
            case render::Aov::Normal:
            case render::Aov::ClearcoatNormal:
            case render::Aov::AnisotropyDirection:
                shown = v * 0.5f + 0.5f;
                break;
            case render::Aov::Albedo:
            case render::Aov::Emissive:
            case render::Aov::Sheen:
                shown = srgbEncode(v);
                break;
            case render::Aov::Position:
            case render::Aov::Depth:
                shown = hi[c] > lo[c] ? (v - lo[c]) / (hi[c] - lo[c]) : 0.5f;
                break;
            default:
                break;
            }
            out[4 * i + c] = toByte(shown);
        }
    }
    return out;
}

} // namespace nacre::view
