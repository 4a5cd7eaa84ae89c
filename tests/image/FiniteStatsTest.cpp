#include "image/FiniteStats.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace nacre::image {
namespace {

ImageF row(std::vector<float> values) {
    ImageF image;
    image.width = static_cast<int>(values.size());
    image.height = 1;
    image.channels = 1;
    image.pixels = std::move(values);
    return image;
}

constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr float infinity = std::numeric_limits<float>::infinity();

TEST(FiniteStats, CountsNanInfinityAndNegativeValuesSeparately) {
    const FiniteStats stats =
        finiteStats(row({0.5f, nan, -infinity, 3.0f, -0.25f, infinity, nan, -0.0f, 1e-30f}));
    EXPECT_EQ(stats.nanCount, 2u);
    EXPECT_EQ(stats.infCount, 2u);
    EXPECT_EQ(stats.negativeCount, 1u) << "-0 is not negative, -infinity counts as infinity";
    EXPECT_EQ(stats.maxValue, 3.0f) << "infinity is not the largest finite value";
    EXPECT_FALSE(stats.allFinite());
}

TEST(FiniteStats, AFiniteImageIsAllFinite) {
    const FiniteStats stats = finiteStats(row({0.0f, 100000.0f, 2.5f}));
    EXPECT_EQ(stats.nanCount, 0u);
    EXPECT_EQ(stats.infCount, 0u);
    EXPECT_EQ(stats.negativeCount, 0u);
    EXPECT_EQ(stats.maxValue, 100000.0f);
    EXPECT_TRUE(stats.allFinite());
}

TEST(FiniteStats, SignalingNanIsCountedToo) {
    const FiniteStats stats = finiteStats(row({std::numeric_limits<float>::signaling_NaN()}));
    EXPECT_EQ(stats.nanCount, 1u);
    EXPECT_TRUE(std::isinf(stats.maxValue)) << "no finite value at all";
}

} // namespace
} // namespace nacre::image
