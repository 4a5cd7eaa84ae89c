// A light's radius of influence (shading::lightRadius, classicRadius; docs/lights.md): beyond it the
// light's illuminance is below the cut-off, at it the cut-off is reached, and the quadratic of the
// classic attenuation is solved without cancellation or overflow, for kq = 0, kl = kq = 0 and kc = 0.
#include "shading/Constants.h"
#include "shading/Lights.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace nacre::shading {
namespace {

// The larger root of a d^2 + b d + c = 0 (c < 0 < b) in long double, by the cancellation-free form
// (the textbook one loses digits even in 64-bit mantissas when b^2 >> 4ac).
double referenceRoot(double a, double b, double c) {
    const long double la = a, lb = b, lc = c;
    return static_cast<double>(-2.0L * lc / (lb + std::sqrt(lb * lb - 4.0L * la * lc)));
}

TEST(LightRadiusTest, RangeWinsWhenGiven) {
    EXPECT_EQ(lightRadius(100.0f, 3.5f, false, vec3(0.0f, 0.0f, 1.0f), 1e-3f), 3.5f);
    EXPECT_EQ(lightRadius(100.0f, 3.5f, true, vec3(1.0f, 0.0f, 0.0f), 1e-3f), 3.5f);
}

TEST(LightRadiusTest, InverseSquareMeetsTheCutoffAtTheRadius) {
    for (float intensity : {1e-3f, 1.0f, 6.0f, 1e4f, 1e9f}) {
        const float cutoff = lightCutoffIlluminance(LIGHT_CUTOFF_RADIANCE, 0.0f);
        const float r = lightRadius(intensity, 0.0f, false, vec3(0.0f, 0.0f, 1.0f), cutoff);
        EXPECT_NEAR(intensity * inverseSquareAttenuation(r, 0.0f) / cutoff, 1.0f, 1e-5f) << intensity;
        EXPECT_LT(intensity * inverseSquareAttenuation(1.001f * r, 0.0f), cutoff) << intensity;
    }
}

TEST(LightRadiusTest, ClassicMeetsTheCutoffAtTheRadius) {
    const vec3 ks[] = {{1.0f, 0.09f, 0.032f}, {1.0f, 0.7f, 1.8f},  {0.0f, 0.0f, 1.0f}, {0.5f, 2.0f, 0.0f},
                       {0.0f, 1.0f, 0.0f},    {0.0f, 0.0f, 1e-6f}, {2.0f, 1e6f, 1e-6f}};
    for (const vec3& k : ks) {
        for (float intensity : {0.5f, 10.0f, 1e5f}) {
            const float cutoff = 1e-3f;
            const float r = lightRadius(intensity, 0.0f, true, k, cutoff);
            const double reference = referenceRoot(k.z, k.y, static_cast<double>(k.x) - intensity / cutoff);
            EXPECT_NEAR(r / reference, 1.0, 1e-5) << k.x << " " << k.y << " " << k.z << " I=" << intensity;
            EXPECT_LE(intensity * classicAttenuation(1.001f * r, k), cutoff * 1.0001f);
        }
    }
}

// b large against a c: the textbook (-b + sqrt(b^2 - 4ac)) / 2a loses every digit to cancellation in
// float (b^2 swamps 4ac), the stable -2c / (b + sqrt(...)) keeps them.
TEST(LightRadiusTest, ClassicRootHasNoCancellation) {
    const vec3 k(0.0f, 1e4f, 1e-4f);
    const float threshold = 2.0f;
    const float r = classicRadius(k, threshold);
    const double reference = referenceRoot(1e-4, 1e4, -2.0);
    EXPECT_NEAR(r / reference, 1.0, 1e-6);
    const float a = k.z, b = k.y, c = -threshold;
    const float naive = (-b + std::sqrt(b * b - 4.0f * a * c)) / (2.0f * a);
    EXPECT_GT(std::abs(naive / static_cast<float>(reference) - 1.0f), 1e-3f); // the naive form is off
}

TEST(LightRadiusTest, ClassicDegenerateCases) {
    // kl = kq = 0: constant attenuation 1 / kc, above the cut-off everywhere or nowhere.
    EXPECT_EQ(classicRadius(vec3(1.0f, 0.0f, 0.0f), 10.0f), MAX_LIGHT_RADIUS);
    EXPECT_EQ(classicRadius(vec3(20.0f, 0.0f, 0.0f), 10.0f), 0.0f);
    EXPECT_EQ(classicRadius(vec3(0.0f, 0.0f, 0.0f), 10.0f), MAX_LIGHT_RADIUS);
    // kq = 0: linear, d = (threshold - kc) / kl.
    EXPECT_FLOAT_EQ(classicRadius(vec3(1.0f, 0.5f, 0.0f), 11.0f), 20.0f);
    // kc = 0: d = sqrt(threshold / kq) for kl = 0.
    EXPECT_FLOAT_EQ(classicRadius(vec3(0.0f, 0.0f, 4.0f), 100.0f), 5.0f);
    // A falling denominator (kq < 0) never stays above the threshold: no finite radius.
    EXPECT_EQ(classicRadius(vec3(1.0f, 1.0f, -1.0f), 10.0f), MAX_LIGHT_RADIUS);
    // kl < 0 with kq > 0: the larger root, by the b < 0 formula.
    EXPECT_NEAR(classicRadius(vec3(1.0f, -2.0f, 1.0f), 4.0f), 3.0f, 1e-6f); // d^2 - 2d - 3 = 0
}

TEST(LightRadiusTest, ExtremesStayFinite) {
    const float inf = std::numeric_limits<float>::infinity();
    const float big = std::numeric_limits<float>::max();
    for (bool classic : {false, true}) {
        for (float intensity : {big, inf}) {
            const float r = lightRadius(intensity, 0.0f, classic, vec3(1.0f, 0.0f, 1.0f), 1e-3f);
            EXPECT_TRUE(std::isfinite(r)) << intensity;
            EXPECT_GT(r, 1e15f);
        }
        EXPECT_TRUE(std::isfinite(lightRadius(1.0f, 0.0f, classic, vec3(1.0f, 0.0f, 1.0f), 0.0f)));
        EXPECT_EQ(lightRadius(0.0f, 0.0f, classic, vec3(1.0f, 0.0f, 1.0f), 1e-3f), 0.0f);
    }
    // Coefficients near the float maximum: b^2 and 4ac would overflow unscaled.
    const float r = classicRadius(vec3(0.0f, 1e30f, 1e30f), 3e38f);
    const double reference = referenceRoot(1e30, 1e30, -3e38);
    EXPECT_NEAR(r / reference, 1.0, 1e-5);
}

TEST(LightRadiusTest, CutoffFollowsExposure) {
    EXPECT_FLOAT_EQ(lightCutoffIlluminance(1.0f, 0.0f), PI);
    EXPECT_FLOAT_EQ(lightCutoffIlluminance(1.0f, 2.0f), PI / 4.0f);
}

} // namespace
} // namespace nacre::shading
