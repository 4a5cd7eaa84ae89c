// The sub-pixel pattern of supersampled frames (render/SubpixelJitter.h): the Halton points it
// documents, inside the pixel and stratified, and a jittered camera that moves the image by exactly
// the offset, perspective and orthographic alike.
#include "render/SubpixelJitter.h"

#include "math/PolygonCoverage.h"
#include "math/Projection.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <stdexcept>

namespace nacre::render {
namespace {

TEST(SubpixelJitterTest, RadicalInverseMirrorsTheDigits) {
    EXPECT_DOUBLE_EQ(radicalInverse(2, 0), 0.0);
    EXPECT_DOUBLE_EQ(radicalInverse(2, 1), 0.5);
    EXPECT_DOUBLE_EQ(radicalInverse(2, 6), 0.375);     // 110 -> 0.011
    EXPECT_DOUBLE_EQ(radicalInverse(3, 5), 7.0 / 9.0); // 12 -> 0.21 in base 3
}

TEST(SubpixelJitterTest, OneSampleIsThePixelCenter) {
    const auto pattern = subpixelPattern(1);
    ASSERT_EQ(pattern.size(), 1u);
    EXPECT_EQ(pattern[0], glm::dvec2(0.0));
    EXPECT_THROW(subpixelPattern(0), std::invalid_argument);
}

TEST(SubpixelJitterTest, HaltonPointsCenteredInsideThePixelAndStratified) {
    // Halton points 1..4 minus 1/2: (0, -1/6), (-1/4, 1/6), (1/4, -7/18), (-3/8, -1/18); their centroid
    // (-3/32, -1/9) moved to the center.
    const auto four = subpixelPattern(4);
    EXPECT_NEAR(four[0].x, 3.0 / 32.0, 1e-15);
    EXPECT_NEAR(four[0].y, -1.0 / 6.0 + 1.0 / 9.0, 1e-15);
    EXPECT_NEAR(four[3].x, -3.0 / 8.0 + 3.0 / 32.0, 1e-15);
    for (const int n : {2, 3, 4, 8, 16, 64, 93, 256}) {
        const auto pattern = subpixelPattern(n);
        ASSERT_EQ(pattern.size(), static_cast<std::size_t>(n));
        glm::dvec2 mean(0.0);
        for (const glm::dvec2& p : pattern) {
            EXPECT_GE(p.x, -0.5);
            EXPECT_LT(p.x, 0.5);
            EXPECT_GE(p.y, -0.5);
            EXPECT_LT(p.y, 0.5);
            mean += p / static_cast<double>(n);
        }
        // Centered but where a point wraps around the pixel (93 and 256 of these), then within 1/N.
        const double bound = n == 93 || n == 256 ? 1.0 / n : 1e-12;
        EXPECT_LE(std::abs(mean.x), bound) << n;
        EXPECT_LE(std::abs(mean.y), bound) << n;
    }
    // A shift keeps the stratification modulo the pixel: base 2 puts 16 consecutive points in 16
    // distinct columns, base 3 puts 9 in 9 distinct rows (the columns and rows shifted alike).
    const auto sixteen = subpixelPattern(16);
    const auto nine = subpixelPattern(9);
    std::set<int> columns, rows;
    for (std::size_t i = 0; i < 16; ++i) {
        const double shifted = sixteen[i].x - sixteen[0].x + 0.5; // the first point's column at 0.5
        columns.insert(static_cast<int>(std::floor(std::fmod(shifted + 2.0, 1.0) * 16.0 + 1e-9)) % 16);
        if (i < 9) {
            const double row = nine[i].y - nine[0].y + 0.5;
            rows.insert(static_cast<int>(std::floor(std::fmod(row + 2.0, 1.0) * 9.0 + 1e-9)) % 9);
        }
    }
    EXPECT_EQ(columns.size(), 16u);
    EXPECT_EQ(rows.size(), 9u);
    EXPECT_EQ(nearestToCenter({{0.4, 0.4}, {0.1, -0.2}, {-0.1, 0.2}}), 1); // the first of equals
    EXPECT_EQ(nearestToCenter(subpixelPattern(1)), 0);
}

glm::dvec2 imageOf(const CameraView& view, const glm::dvec3& world, int width, int height) {
    const glm::dvec4 clip = glm::dmat4(view.viewProjection()) * glm::dvec4(world - view.eye, 1.0);
    return math::clipToImage(clip, width, height);
}

struct JitterCase {
    const char* name;
    bool orthographic;
};

class JitteredViewTest : public ::testing::TestWithParam<JitterCase> {};

TEST_P(JitteredViewTest, MovesTheImageByMinusTheOffset) {
    constexpr int WIDTH = 320, HEIGHT = 180;
    CameraView view;
    view.eye = glm::dvec3(1.0, 2.0, 3.0);
    view.orthographic = GetParam().orthographic;
    view.projection = view.orthographic ? math::orthographicReversedZ(1.6f, 0.9f, 0.1f, 50.0f)
                                        : math::perspectiveReversedZ(0.8f, 16.0f / 9.0f, 0.1f, std::nullopt);
    const glm::dvec2 offset(0.3125, -0.4);
    const CameraView jittered = jitteredView(view, offset, WIDTH, HEIGHT);
    for (const glm::dvec3 point :
         {glm::dvec3(1.2, 2.1, -1.0), glm::dvec3(0.1, 2.5, -7.0), glm::dvec3(1.0, 2.0, -20.0)}) {
        // The point the unjittered image shows at p + offset is where the jittered one shows it at p.
        const glm::dvec2 before = imageOf(view, point, WIDTH, HEIGHT);
        const glm::dvec2 after = imageOf(jittered, point, WIDTH, HEIGHT);
        EXPECT_NEAR(after.x, before.x - offset.x, 2e-4) << GetParam().name;
        EXPECT_NEAR(after.y, before.y - offset.y, 2e-4) << GetParam().name;
    }
}

INSTANTIATE_TEST_SUITE_P(Cameras, JitteredViewTest,
                         ::testing::Values(JitterCase{"perspective", false},
                                           JitterCase{"orthographic", true}),
                         [](const auto& param) { return std::string(param.param.name); });

} // namespace
} // namespace nacre::render
