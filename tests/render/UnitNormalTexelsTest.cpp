// A normal map's texels made unit before its mip chain (render/UnitNormalTexels.h): directions kept,
// lengths 1 to the 8-bit step, alpha untouched, texels without a direction left alone.
#include "render/UnitNormalTexels.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::render {
namespace {

float decoded(std::uint8_t code) {
    return static_cast<float>(code) / 255.0f * 2.0f - 1.0f;
}

TEST(UnitNormalTexelsTest, ShortNormalsBecomeUnitInTheirDirection) {
    // (0.5, 0, 0.5) encoded, a JPEG-like short normal; an already unit one; a flat one; a centered one.
    std::vector<std::uint8_t> rgba = {191, 128, 191, 7, 255, 128, 128, 200,
                                      128, 128, 255, 9, 128, 128, 128, 42};
    const std::vector<std::uint8_t> before = rgba;
    normalizeNormalTexels(rgba);
    for (std::size_t t = 0; t < 3; ++t) {
        const float x = decoded(rgba[t * 4]), y = decoded(rgba[t * 4 + 1]), z = decoded(rgba[t * 4 + 2]);
        EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), 1.0f, 0.0068f) << t; // within the 8-bit step
        EXPECT_EQ(rgba[t * 4 + 3], before[t * 4 + 3]);                     // alpha kept (packed metallic)
    }
    EXPECT_NEAR(decoded(rgba[0]), std::sqrt(0.5f), 1.0f / 255.0f); // 45 degrees, made unit
    EXPECT_NEAR(decoded(rgba[2]), std::sqrt(0.5f), 1.0f / 255.0f);
    EXPECT_EQ(std::vector<std::uint8_t>(rgba.begin() + 4, rgba.begin() + 12),
              std::vector<std::uint8_t>(before.begin() + 4, before.begin() + 12)); // already unit: as is
    EXPECT_EQ(std::vector<std::uint8_t>(rgba.begin() + 12, rgba.end()),
              std::vector<std::uint8_t>(before.begin() + 12, before.end())); // no direction: as is
}

} // namespace
} // namespace nacre::render
