#include "image/Compare.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace nacre::image {
namespace {

ImageF constant(int width, int height, int channels, float value) {
    ImageF image;
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.pixels.assign(static_cast<std::size_t>(width * height * channels), value);
    return image;
}

constexpr CompareThresholds defaults{};

TEST(CompareImages, IdenticalImagesPassWithZeroError) {
    const ImageF image = constant(8, 4, 3, 0.5f);
    const CompareResult result = compareImages(image, image, defaults);
    EXPECT_TRUE(result.passed);
    EXPECT_FALSE(result.sizeMismatch);
    EXPECT_EQ(result.mean, 0.0);
    EXPECT_EQ(result.rms, 0.0);
    EXPECT_EQ(result.max, 0.0);
    EXPECT_EQ(result.fractionOverThreshold, 0.0);
}

TEST(CompareImages, MetricsMatchAHandComputedCase) {
    // 2x2, one channel; differences 0, 0.1, 0.2, 0.5 with the largest at (1,1).
    ImageF a = constant(2, 2, 1, 0.0f);
    ImageF b = constant(2, 2, 1, 0.0f);
    b.at(1, 0, 0) = 0.1f;
    b.at(0, 1, 0) = -0.2f; // absolute difference
    a.at(1, 1, 0) = 0.75f;
    b.at(1, 1, 0) = 0.25f;
    const CompareResult result = compareImages(a, b, {0.15f, 0.5f, 1.0f});
    EXPECT_NEAR(result.mean, (0.1 + 0.2 + 0.5) / 4.0, 1e-7);
    EXPECT_NEAR(result.rms, std::sqrt((0.01 + 0.04 + 0.25) / 4.0), 1e-7);
    EXPECT_NEAR(result.max, 0.5, 1e-7);
    EXPECT_EQ(result.maxX, 1);
    EXPECT_EQ(result.maxY, 1);
    EXPECT_DOUBLE_EQ(result.fractionOverThreshold, 0.5); // 0.2 and 0.5 exceed 0.15
    EXPECT_TRUE(result.passed);                          // 0.5 is not more than 0.5
}

TEST(CompareImages, APixelFailsWhenAnyOneChannelIsOverTheThreshold) {
    const ImageF a = constant(10, 10, 4, 0.0f);
    ImageF b = a;
    b.at(3, 7, 2) = 0.05f; // only the blue channel of one pixel
    const CompareResult result = compareImages(a, b, {0.02f, 0.0f, 1.0f});
    EXPECT_DOUBLE_EQ(result.fractionOverThreshold, 0.01);
    EXPECT_EQ(result.maxX, 3);
    EXPECT_EQ(result.maxY, 7);
    EXPECT_FALSE(result.passed); // any failing pixel is too many with failFraction 0
}

TEST(CompareImages, FailsWhenTheFailingFractionExceedsTheLimit) {
    // 1000 pixels: 1 failing pixel is exactly 0.001 (passes), 2 are over it (fails).
    const ImageF a = constant(100, 10, 1, 0.5f);
    ImageF b = a;
    b.at(0, 0, 0) = 0.6f;
    EXPECT_TRUE(compareImages(a, b, defaults).passed);
    b.at(50, 5, 0) = 0.6f;
    const CompareResult result = compareImages(a, b, defaults);
    EXPECT_DOUBLE_EQ(result.fractionOverThreshold, 0.002);
    EXPECT_FALSE(result.passed);
}

TEST(CompareImages, DifferencesAtOrBelowTheThresholdDoNotCount) {
    const ImageF a = constant(4, 4, 3, 0.0f);
    const ImageF b = constant(4, 4, 3, 0.015f);
    const CompareResult result = compareImages(a, b, defaults);
    EXPECT_EQ(result.fractionOverThreshold, 0.0);
    EXPECT_TRUE(result.passed);
}

TEST(CompareImages, OneLargeDifferenceIsAHardFail) {
    // 1 pixel in 1000 is within failFraction, but its difference exceeds hardFailThreshold.
    const ImageF a = constant(100, 10, 3, 0.0f);
    ImageF b = a;
    b.at(42, 3, 0) = 0.3f;
    const CompareResult result = compareImages(a, b, defaults);
    EXPECT_DOUBLE_EQ(result.fractionOverThreshold, 0.001);
    EXPECT_NEAR(result.max, 0.3, 1e-7);
    EXPECT_EQ(result.maxX, 42);
    EXPECT_EQ(result.maxY, 3);
    EXPECT_FALSE(result.passed);
}

TEST(CompareImages, SizeMismatchFails) {
    const CompareResult wider = compareImages(constant(4, 4, 3, 0.0f), constant(5, 4, 3, 0.0f), defaults);
    EXPECT_TRUE(wider.sizeMismatch);
    EXPECT_FALSE(wider.passed);
    const CompareResult taller = compareImages(constant(4, 4, 3, 0.0f), constant(4, 5, 3, 0.0f), defaults);
    EXPECT_TRUE(taller.sizeMismatch);
    const CompareResult moreChannels =
        compareImages(constant(4, 4, 3, 0.0f), constant(4, 4, 4, 0.0f), defaults);
    EXPECT_TRUE(moreChannels.sizeMismatch);
    EXPECT_FALSE(moreChannels.passed);
}

TEST(CompareImages, NanIsAlwaysAHardFail) {
    const ImageF a = constant(100, 100, 3, 0.5f);
    ImageF b = a;
    b.at(9, 9, 1) = std::numeric_limits<float>::quiet_NaN();
    const CompareResult result = compareImages(a, b, {0.02f, 1.0f, 1e30f});
    EXPECT_TRUE(std::isinf(result.max));
    EXPECT_EQ(result.maxX, 9);
    EXPECT_EQ(result.maxY, 9);
    EXPECT_FALSE(result.passed);
    EXPECT_FALSE(compareImages(b, b, defaults).passed) << "NaN must not even match itself";
}

TEST(CompareImages, EqualInfinitiesMatchButDifferentOnesFail) {
    const float infinity = std::numeric_limits<float>::infinity();
    const ImageF a = constant(3, 3, 3, infinity);
    EXPECT_TRUE(compareImages(a, a, defaults).passed);
    EXPECT_FALSE(compareImages(a, constant(3, 3, 3, -infinity), defaults).passed);
    EXPECT_FALSE(compareImages(a, constant(3, 3, 3, 1.0f), defaults).passed);
}

TEST(DiffImage, IsTheScaledAbsoluteDifferenceWithOpaqueAlpha) {
    ImageF a = constant(2, 1, 4, 0.5f);
    ImageF b = constant(2, 1, 4, 0.5f);
    a.at(1, 0, 0) = 0.6f;
    b.at(1, 0, 2) = 0.55f;
    b.at(0, 0, 3) = 0.0f; // an alpha difference
    const ImageF diff = diffImage(a, b, 4.0f);
    ASSERT_EQ(diff.width, 2);
    ASSERT_EQ(diff.height, 1);
    ASSERT_EQ(diff.channels, 4);
    EXPECT_NEAR(diff.at(1, 0, 0), 0.4f, 1e-6f);
    EXPECT_NEAR(diff.at(1, 0, 1), 0.0f, 1e-6f);
    EXPECT_NEAR(diff.at(1, 0, 2), 0.2f, 1e-6f);
    EXPECT_EQ(diff.at(0, 0, 3), 1.0f);
    EXPECT_EQ(diff.at(1, 0, 3), 1.0f);
}

TEST(DiffImage, ThreeChannelImagesKeepEveryChannel) {
    const ImageF diff = diffImage(constant(2, 2, 3, 0.0f), constant(2, 2, 3, 0.125f), 2.0f);
    for (const float value : diff.pixels) EXPECT_FLOAT_EQ(value, 0.25f);
}

TEST(DiffImage, ShapeMismatchThrows) {
    EXPECT_THROW(diffImage(constant(2, 2, 3, 0.0f), constant(2, 3, 3, 0.0f), 1.0f), ImageError);
}

} // namespace
} // namespace nacre::image
