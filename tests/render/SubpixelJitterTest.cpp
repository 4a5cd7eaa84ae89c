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

TEST(SubpixelJitterTest, HaltonPointsInsideThePixelAndStratified) {
    const auto four = subpixelPattern(4);
    EXPECT_EQ(four[0], glm::dvec2(0.0, 1.0 / 3.0 - 0.5));
    EXPECT_EQ(four[1], glm::dvec2(-0.25, 2.0 / 3.0 - 0.5));
    // A prefix of a longer pattern: the viewer's accumulation and a shot of N samples agree.
    const auto sixteen = subpixelPattern(16);
    for (std::size_t i = 0; i < four.size(); ++i) EXPECT_EQ(four[i], sixteen[i]);
    // Base 2 puts 2^k consecutive points in 2^k distinct columns; base 3, 3^k in distinct rows.
    std::set<int> columns, rows;
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_GE(sixteen[i].x, -0.5);
        EXPECT_LT(sixteen[i].x, 0.5);
        EXPECT_GE(sixteen[i].y, -0.5);
        EXPECT_LT(sixteen[i].y, 0.5);
        // (Rounding: 1/9 is a hair below its row's start in binary.)
        columns.insert(static_cast<int>(std::floor((sixteen[i].x + 0.5) * 16.0 + 1e-9)));
        if (i < 9) rows.insert(static_cast<int>(std::floor((subpixelPattern(9)[i].y + 0.5) * 9.0 + 1e-9)));
    }
    EXPECT_EQ(columns.size(), 16u);
    EXPECT_EQ(rows.size(), 9u);
    EXPECT_EQ(nearestToCenter(four), 0);                                   // (0, -1/6)
    EXPECT_EQ(nearestToCenter({{0.4, 0.4}, {0.1, -0.2}, {-0.1, 0.2}}), 1); // the first of equals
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
