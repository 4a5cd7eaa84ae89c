#include "render/UnitNormalTexels.h"

#include <algorithm>
#include <cmath>

namespace nacre::render {

void normalizeNormalTexels(std::vector<std::uint8_t>& rgba) {
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
        float v[3];
        for (int c = 0; c < 3; ++c)
            v[c] = static_cast<float>(rgba[i + static_cast<std::size_t>(c)]) / 255.0f * 2.0f - 1.0f;
        const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (length < MIN_NORMAL_TEXEL_LENGTH) continue;
        for (int c = 0; c < 3; ++c) {
            const float encoded = (v[c] / length * 0.5f + 0.5f) * 255.0f;
            rgba[i + static_cast<std::size_t>(c)] =
                static_cast<std::uint8_t>(std::clamp(std::lround(encoded), 0L, 255L));
        }
    }
}

} // namespace nacre::render
