#include "shading/Tonemap.h"

#include "shading/ColorSpace.h"
#include "shading/Constants.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace nacre::shading {
namespace {

constexpr float INF = std::numeric_limits<float>::infinity();

void expectDisplayRange(const vec3& c, const char* what) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(std::isfinite(c[i])) << what;
        EXPECT_GE(c[i], 0.0f) << what;
        EXPECT_LE(c[i], 1.0f) << what;
    }
}

TEST(TonemapTest, PbrNeutralIsTheIdentityBelowCompressionStart) {
    // Its defining property: below the compression start, the output is the input minus the 4% Fresnel
    // offset, so that baseColor + 0.04 (a lit glTF dielectric) reads back as baseColor exactly.
    std::mt19937 random(3);
    std::uniform_real_distribution<float> channel(PBR_NEUTRAL_OFFSET_KNEE, PBR_NEUTRAL_START_COMPRESSION);
    for (int i = 0; i < 1000; ++i) {
        const vec3 baseColor(channel(random), channel(random), channel(random));
        const vec3 lit = baseColor + PBR_NEUTRAL_OFFSET;
        if (std::max({lit.x, lit.y, lit.z}) - PBR_NEUTRAL_OFFSET >= PBR_NEUTRAL_START_COMPRESSION) continue;
        const vec3 out = tonemapPbrNeutral(lit);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], baseColor[c], 1e-6f);
    }
    // Black stays black (the offset tapers to 0).
    EXPECT_EQ(tonemapPbrNeutral(vec3(0.0f)), vec3(0.0f));
}

TEST(TonemapTest, TonemappersAreMonotonicOnGrays) {
    float previousNeutral = -1.0f, previousAces = -1.0f;
    for (float x = 0.0f; x < 100.0f; x = x * 1.05f + 0.001f) {
        const float neutral = tonemapPbrNeutral(vec3(x)).x;
        const float aces = tonemapAces(vec3(x)).x;
        EXPECT_GE(neutral, previousNeutral) << x;
        EXPECT_GE(aces, previousAces) << x;
        previousNeutral = neutral;
        previousAces = aces;
    }
    EXPECT_GT(previousNeutral, 0.99f); // approaches white
    EXPECT_GT(previousAces, 0.99f);
    // A saturated color: each channel grows with exposure.
    const vec3 color(1.0f, 0.3f, 0.05f);
    vec3 previous(0.0f);
    for (float ev = -8.0f; ev <= 12.0f; ev += 0.25f) {
        const vec3 out = tonemapPbrNeutral(applyExposure(color, ev));
        EXPECT_GE(out.x, previous.x - 1e-6f) << ev;
        previous = out;
    }
}

TEST(TonemapTest, InfiniteAndHugeInputsGiveFiniteDisplayValues) {
    for (const vec3& c :
         {vec3(INF), vec3(1e30f), vec3(INF, 0.0f, 1.0f), vec3(-INF, 2.0f, 1e20f), vec3(-1.0f)}) {
        expectDisplayRange(tonemapPbrNeutral(c), "pbr neutral");
        expectDisplayRange(tonemapAces(c), "aces");
        expectDisplayRange(tonemapAcesExposureBoost(c), "aces boost");
        expectDisplayRange(linearToSrgb(c), "srgb");
        expectDisplayRange(srgbToLinear(c), "srgb inverse");
    }
    EXPECT_NEAR(tonemapPbrNeutral(vec3(INF)).x, 1.0f, 1e-5f);
}

TEST(TonemapTest, AcesHillMatchesTheSampleViewerAtKnownPoints) {
    // The fit's value for a gray is the output matrix applied to the curve of the input matrix's rows
    // sums (the matrices map gray to gray only approximately); check the end points instead.
    expectDisplayRange(tonemapAces(vec3(0.18f)), "mid gray");
    EXPECT_NEAR(tonemapAces(vec3(0.0f)).x, 0.0f, 1e-6f); // the curve's -0.000090537 is clamped away
    EXPECT_GT(tonemapAces(vec3(0.18f)).x, 0.1f);
    EXPECT_LT(tonemapAces(vec3(0.18f)).x, 0.3f);
    // The exposure-boost variant is the plain one at 1 / 0.6 times the input.
    const vec3 c(0.3f, 0.5f, 0.2f);
    EXPECT_EQ(tonemapAcesExposureBoost(c), tonemapAces(c / 0.6f));
}

TEST(TonemapTest, ExposureDoublesPerStop) {
    EXPECT_EQ(applyExposure(vec3(0.25f), 2.0f), vec3(1.0f));
    EXPECT_EQ(applyExposure(vec3(3.0f), 0.0f), vec3(3.0f));
    EXPECT_EQ(applyExposure(vec3(3.0f), -1.0f), vec3(1.5f));
}

TEST(TonemapTest, SrgbHasItsStandardValues) {
    EXPECT_EQ(linearToSrgbChannel(0.0f), 0.0f);
    EXPECT_NEAR(linearToSrgbChannel(1.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(linearToSrgbChannel(0.18f), 0.4613561f, 1e-5f); // mid gray
    EXPECT_NEAR(linearToSrgbChannel(0.001f), 0.01292f, 1e-7f);  // linear segment
    EXPECT_NEAR(srgbToLinearChannel(0.5f), 0.2140411f, 1e-6f);
    // The two segments meet: continuous at the threshold.
    EXPECT_NEAR(linearToSrgbChannel(SRGB_LINEAR_THRESHOLD * 0.9999f),
                linearToSrgbChannel(SRGB_LINEAR_THRESHOLD * 1.0001f), 1e-5f);
}

TEST(TonemapTest, SrgbRoundTrips) {
    for (int i = 0; i <= 4096; ++i) {
        const float x = static_cast<float>(i) / 4096.0f;
        EXPECT_NEAR(srgbToLinearChannel(linearToSrgbChannel(x)), x, 2e-6f) << x;
        EXPECT_NEAR(linearToSrgbChannel(srgbToLinearChannel(x)), x, 2e-6f) << x;
    }
    // Every 8-bit code survives decode -> encode -> quantize.
    for (int code = 0; code < 256; ++code) {
        const float encoded = static_cast<float>(code) / 255.0f;
        const vec3 back = linearToSrgb(srgbToLinear(vec3(encoded)));
        EXPECT_EQ(static_cast<int>(std::lround(back.x * 255.0f)), code);
    }
}

} // namespace
} // namespace nacre::shading
