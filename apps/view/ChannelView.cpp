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

}  // namespace

std::vector<std::uint8_t> channelToDisplay(render::Aov aov, const std::vector<float>& linear, int width, int height) {
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<std::uint8_t> out(count * 4, BACKGROUND);
    std::array<float, 3> lo{}, hi{};
    lo.fill(std::numeric_limits<float>::max());
    hi.fill(std::numeric_limits<float>::lowest());
    const bool ranged = aov == render::Aov::Position || aov == render::Aov::Depth;
    if (ranged) {
        for (std::size_t i = 0; i < count; ++i) {
            if (linear[4 * i + 3] == 0.0f) continue;
            for (int c = 0; c < 3; ++c) {
                lo[c] = std::min(lo[c], linear[4 * i + c]);
                hi[c] = std::max(hi[c], linear[4 * i + c]);
            }
        }
    }
    for (std::size_t i = 0; i < count; ++i) {
        out[4 * i + 3] = 255;
        if (linear[4 * i + 3] == 0.0f) continue;
        for (int c = 0; c < 3; ++c) {
            const float v = linear[4 * i + c];
            float shown = v;
            switch (aov) {
            case render::Aov::Normal: shown = v * 0.5f + 0.5f; break;
            case render::Aov::Albedo:
            case render::Aov::Emissive: shown = srgbEncode(v); break;
            case render::Aov::Position:
            case render::Aov::Depth: shown = hi[c] > lo[c] ? (v - lo[c]) / (hi[c] - lo[c]) : 0.5f; break;
            default: break;
            }
            out[4 * i + c] = toByte(shown);
        }
    }
    return out;
}

}  // namespace nacre::view
