// Guards the direction convention (documented in EnvironmentMap.h and docs/environment.md), the
// solid angles (they sum to 4 pi), and sanitizing of NaN, Inf and negative texels.
#include "environment/EnvironmentMap.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace nacre::environment {
namespace {

TEST(EnvironmentMapTest, DirectionConvention) {
    const auto expectNear = [](glm::vec3 a, glm::vec3 b) {
        EXPECT_NEAR(a.x, b.x, 1e-6f);
        EXPECT_NEAR(a.y, b.y, 1e-6f);
        EXPECT_NEAR(a.z, b.z, 1e-6f);
    };
    expectNear(directionFromUv(0.5f, 0.5f), {1, 0, 0});   // image center: +X
    expectNear(directionFromUv(0.75f, 0.5f), {0, 0, 1});  // three quarters across: +Z
    expectNear(directionFromUv(0.25f, 0.5f), {0, 0, -1}); // one quarter: -Z
    expectNear(directionFromUv(0.0f, 0.5f), {-1, 0, 0});  // the left edge: -X
    expectNear(directionFromUv(0.3f, 0.0f), {0, 1, 0});   // top row: up
    for (glm::vec2 uv : {glm::vec2(0.1f, 0.2f), glm::vec2(0.6f, 0.7f), glm::vec2(0.9f, 0.45f)}) {
        const glm::vec2 back = uvFromDirection(directionFromUv(uv.x, uv.y));
        EXPECT_NEAR(back.x, uv.x, 1e-5f);
        EXPECT_NEAR(back.y, uv.y, 1e-5f);
    }
}

TEST(EnvironmentMapTest, SolidAnglesSumToTheSphere) {
    double total = 0.0;
    for (int y = 0; y < 64; ++y) total += 128 * texelSolidAngle(y, 128, 64);
    EXPECT_NEAR(total, 4.0 * 3.14159265358979323846, 1e-12);
}

TEST(EnvironmentMapTest, SanitizesNanInfAndNegativeTexels) {
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<glm::vec3> texels(8, glm::vec3(0.5f));
    texels[0] = glm::vec3(std::nanf(""), 1.0f, 2.0f);
    texels[1] = glm::vec3(inf, -inf, -3.0f);
    texels[2] = glm::vec3(7.0f, 0.0f, 0.0f);
    const EnvironmentMap map = environmentFromTexels(4, 2, texels, "test");
    EXPECT_EQ(map.sanitized.nan, 1u);
    EXPECT_EQ(map.sanitized.positiveInf, 1u);
    EXPECT_EQ(map.sanitized.negativeInf, 1u);
    EXPECT_EQ(map.sanitized.negative, 1u);
    EXPECT_EQ(map.texels[0], glm::vec3(0.0f, 1.0f, 2.0f));
    EXPECT_EQ(map.texels[1], glm::vec3(7.0f, 0.0f, 0.0f)); // +Inf becomes the largest finite value
    for (const auto& texel : map.texels)
        for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(texel[c]) && texel[c] >= 0.0f);
}

TEST(EnvironmentMapTest, UnreadableFileIsAClearError) {
    try {
        loadEnvironmentMap("/nonexistent/sky.hdr");
        FAIL();
    } catch (const EnvironmentError& error) {
        EXPECT_NE(std::string(error.what()).find("/nonexistent/sky.hdr"), std::string::npos);
    }
}

TEST(EnvironmentMapTest, RotationTurnsAboutUp) {
    const glm::vec3 turned = environmentRotation(90.0f) * glm::vec3(1, 0, 0);
    EXPECT_NEAR(turned.x, 0.0f, 1e-6f);
    EXPECT_NEAR(turned.y, 0.0f, 1e-6f);
    EXPECT_NEAR(std::abs(turned.z), 1.0f, 1e-6f);
}

} // namespace
} // namespace nacre::environment
