#include "shading/Lights.h"

#include "shading/Constants.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::shading {
namespace {

TEST(LightsTest, InverseSquareWithoutRange) {
    for (float d : {0.05f, 0.5f, 1.0f, 2.0f, 10.0f, 1000.0f}) {
        EXPECT_FLOAT_EQ(inverseSquareAttenuation(d, 0.0f), 1.0f / (d * d)) << d;
        EXPECT_FLOAT_EQ(inverseSquareAttenuation(d, -1.0f), 1.0f / (d * d)) << d; // negative: infinite too
    }
}

TEST(LightsTest, DistanceZeroStaysFinite) {
    const float bound = 1.0f / (MIN_LIGHT_DISTANCE * MIN_LIGHT_DISTANCE);
    EXPECT_FLOAT_EQ(inverseSquareAttenuation(0.0f, 0.0f), bound);
    EXPECT_FLOAT_EQ(inverseSquareAttenuation(0.0f, 5.0f), bound);
    EXPECT_FLOAT_EQ(inverseSquareAttenuation(1e-9f, 0.0f), bound);
    EXPECT_FLOAT_EQ(inverseSquareAttenuation(MIN_LIGHT_DISTANCE, 0.0f), bound); // continuous at the clamp
}

TEST(LightsTest, RangeWindowIsZeroBeyondRangeAndContinuous) {
    const float range = 4.0f;
    EXPECT_EQ(rangeWindow(range, range), 0.0f);
    EXPECT_EQ(rangeWindow(range * 1.0001f, range), 0.0f);
    EXPECT_EQ(rangeWindow(1e30f, range), 0.0f);
    EXPECT_EQ(inverseSquareAttenuation(range, range), 0.0f);
    EXPECT_EQ(inverseSquareAttenuation(2.0f * range, range), 0.0f);
    EXPECT_EQ(rangeWindow(0.0f, range), 1.0f);
    EXPECT_EQ(rangeWindow(3.0f, 0.0f), 1.0f);
    EXPECT_NEAR(rangeWindow(2.0f, range), 1.0f - 1.0f / 16.0f, 1e-7f);
    // Continuous and non-increasing: small steps in d give small, non-positive steps in the window.
    float previous = rangeWindow(0.0f, range);
    for (float d = 0.001f; d <= 1.2f * range; d += 0.001f) {
        const float w = rangeWindow(d, range);
        EXPECT_LE(w, previous + 1e-7f) << d;
        EXPECT_LT(previous - w, 0.01f) << d; // the slope is at most 4 / range = 1 per metre
        previous = w;
    }
}

TEST(LightsTest, ClassicAttenuationMatchesTheCourse) {
    for (float d : {0.0f, 0.005f, 0.5f, 1.0f, 3.0f, 100.0f}) {
        EXPECT_FLOAT_EQ(classicAttenuation(d, vec3(0.0f, 0.0f, 1.0f)), inverseSquareAttenuation(d, 0.0f))
            << d;
        EXPECT_FLOAT_EQ(classicAttenuation(d, vec3(1.0f, 0.0f, 0.0f)), 1.0f) << d;
        EXPECT_FLOAT_EQ(classicAttenuation(d, vec3(1.0f, 0.5f, 0.25f)),
                        1.0f / (1.0f + 0.5f * d + 0.25f * d * d))
            << d;
    }
    const float allZero = classicAttenuation(2.0f, vec3(0.0f));
    EXPECT_TRUE(std::isfinite(allZero));
    EXPECT_FLOAT_EQ(allZero, 1.0f / MIN_CLASSIC_ATTENUATION_DENOMINATOR);
}

// The spot points down -z from the origin; the point is at angle `angle` from the axis.
float spotAt(float angle, float outer, float inner) {
    const vec3 point(std::sin(angle) * 3.0f, 0.0f, -std::cos(angle) * 3.0f);
    return spotAttenuation(-point, vec3(0.0f, 0.0f, -2.0f), std::cos(outer), std::cos(inner));
}

TEST(LightsTest, SpotIsOneInsideZeroOutsideMonotonicBetween) {
    const float inner = 0.3f, outer = 0.6f;
    EXPECT_FLOAT_EQ(spotAt(0.0f, outer, inner), 1.0f);
    EXPECT_FLOAT_EQ(spotAt(0.29f, outer, inner), 1.0f);
    EXPECT_EQ(spotAt(0.61f, outer, inner), 0.0f);
    EXPECT_EQ(spotAt(2.5f, outer, inner), 0.0f); // behind the spot
    float previous = 1.0f;
    for (float angle = inner; angle <= outer; angle += 0.001f) {
        const float a = spotAt(angle, outer, inner);
        EXPECT_LE(a, previous) << angle;
        EXPECT_GE(a, 0.0f);
        previous = a;
    }
    // The specification's curve: the square of the linear ramp in cosine.
    const float mid = 0.45f;
    const float t = (std::cos(mid) - std::cos(outer)) / (std::cos(inner) - std::cos(outer));
    EXPECT_NEAR(spotAt(mid, outer, inner), t * t, 1e-5f);
}

TEST(LightsTest, SpotWithEqualConesIsAFiniteStep) {
    const float cone = 0.5f;
    EXPECT_EQ(spotAt(cone + 0.01f, cone, cone), 0.0f);
    EXPECT_FLOAT_EQ(spotAt(cone - 0.01f, cone, cone), 1.0f);
    EXPECT_TRUE(std::isfinite(spotAt(cone, cone, cone)));
    EXPECT_TRUE(
        std::isfinite(spotAttenuation(vec3(0.0f), vec3(0.0f, 0.0f, -1.0f), 0.5f, 0.5f))); // zero vector
}

} // namespace
} // namespace nacre::shading
