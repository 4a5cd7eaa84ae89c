// The G-buffer's words (engine/shading/GBufferPacking.h) keep what the float and unorm targets they
// replaced kept: each test states the target's precision and holds the packing to it.
#include "shading/GBufferPacking.h"

#include "shading/ColorSpace.h"
#include "shading/Constants.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace nacre::shading {
namespace {

// An octahedral normal in 2x16 bits, rounded to the nearest codes as the RGBA16 target rounded them:
// 6.4e-5 rad at worst over 100000 random directions (the octahedron's cells are stretched near its
// folds), 2.2e-5 at the poles.
constexpr float MAX_NORMAL_ANGLE = 7e-5f;

TEST(GBufferPackingTest, NormalKeepsSixteenBitOctahedralPrecision) {
    std::mt19937 random(11);
    std::normal_distribution<float> gaussian;
    float worst = 0.0f;
    for (int i = 0; i < 100000; ++i) {
        vec3 n(gaussian(random), gaussian(random), gaussian(random));
        if (glm::length(n) < 1e-3f) continue;
        n = glm::normalize(n);
        const vec3 decoded = unpackNormal(packNormal(n));
        // The chord, not acos of the dot product: in float, acos(1 - 2^-23) is already 5e-4.
        worst = std::max(worst, glm::length(decoded - n));
    }
    EXPECT_LT(worst, MAX_NORMAL_ANGLE);
    // The axes too (0.5 is no unorm16 code: the poles come back 2.2e-5 rad off, docs/numerics.md).
    for (const vec3 axis : {vec3(0, 0, 1), vec3(0, 0, -1), vec3(1, 0, 0), vec3(0, -1, 0)})
        EXPECT_LT(glm::length(unpackNormal(packNormal(axis)) - axis), MAX_NORMAL_ANGLE);
}

// Every 8-bit sRGB code decodes and encodes back to itself: the base color keeps the SRGB8 target's
// codes exactly, and occlusion its unorm8 codes.
TEST(GBufferPackingTest, BaseColorCodesRoundTripExactly) {
    for (uint code = 0; code < 256; ++code) {
        const float linear = srgbToLinearChannel(static_cast<float>(code) / 255.0f);
        const uint word = packBaseColorOcclusion(vec3(linear, 0.0f, 1.0f), static_cast<float>(code) / 255.0f);
        EXPECT_EQ(word & 0xffu, code) << "red code " << code;
        EXPECT_EQ((word >> 8) & 0xffu, 0u);
        EXPECT_EQ((word >> 16) & 0xffu, 255u);
        EXPECT_EQ(word >> 24, code) << "occlusion code " << code;
        const vec4 decoded = unpackBaseColorOcclusion(word);
        EXPECT_NEAR(decoded.x, linear, 1e-6f * linear); // code * (1 / 255) may round apart from code / 255
        EXPECT_FLOAT_EQ(decoded.w, static_cast<float>(code) / 255.0f);
    }
}

// The decode table is the exact curve: each entry within 1e-6 of srgbToLinearChannel, whose float pow
// is the less exact of the two (a few ulps).
TEST(GBufferPackingTest, DecodeTableIsTheSrgbCurve) {
    for (uint code = 0; code < 256; ++code) {
        const float exact = srgbToLinearChannel(static_cast<float>(code) / 255.0f);
        const float decoded = unpackBaseColorOcclusion(code).x;
        EXPECT_NEAR(decoded, exact, 1e-6f * exact) << "code " << code;
    }
}

// The encode is the exactly rounded curve, round(255 linearToSrgb(x)) in double, over a dense sweep;
// within one float ulp of a decision threshold (a tie, to float precision) either neighbour is right.
TEST(GBufferPackingTest, EncodeIsTheExactlyRoundedCurve) {
    const auto codes = [](double x) { // 255 linearToSrgb(x), in double
        x = std::clamp(x, 0.0, 1.0);
        return 255.0 * (x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055);
    };
    // The thresholds are floats: a value within 1e-5 codes of a tie may round either way (5 of the
    // sweep's 2000001 do, the worst 3.5e-6 codes from the tie).
    constexpr double TIE = 1e-5;
    int mismatches = 0;
    for (int i = 0; i <= 2000000; ++i) {
        const float x = static_cast<float>(i) / 2000000.0f;
        const double s = codes(x);
        const bool tie = std::abs(s - std::floor(s) - 0.5) < TIE;
        if (!tie && srgb8Code(x) != static_cast<uint>(std::floor(s + 0.5))) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0);
    for (uint code = 0; code < 255; ++code) {
        const double s = (code + 0.5) / 255.0;
        const float threshold =
            static_cast<float>(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
        EXPECT_EQ(srgb8Code(std::nextafter(std::nextafter(threshold, 0.0f), 0.0f)), code);
        EXPECT_EQ(srgb8Code(std::nextafter(std::nextafter(threshold, 2.0f), 2.0f)), code + 1);
    }
    EXPECT_EQ(srgb8Code(-1.0f), 0u);
    EXPECT_EQ(srgb8Code(7.0f), 255u);
}

// A linear base color comes back within half an 8-bit sRGB step of itself, out-of-range inputs clamped.
TEST(GBufferPackingTest, BaseColorWithinHalfAnSrgbStep) {
    for (int i = 0; i <= 10000; ++i) {
        const float linear = static_cast<float>(i) / 10000.0f;
        const float decoded = unpackBaseColorOcclusion(packBaseColorOcclusion(vec3(linear), 1.0f)).x;
        EXPECT_LE(std::abs(linearToSrgbChannel(decoded) - linearToSrgbChannel(linear)), 0.5f / 255.0f + 1e-6f)
            << linear;
    }
    const vec4 clamped = unpackBaseColorOcclusion(packBaseColorOcclusion(vec3(-1.0f, 2.0f, 0.0f), 7.0f));
    EXPECT_EQ(clamped.x, 0.0f);
    EXPECT_EQ(clamped.y, 1.0f);
    EXPECT_EQ(clamped.w, 1.0f);
}

TEST(GBufferPackingTest, UnormSixteenWithinHalfAStep) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (int i = 0; i < 10000; ++i) {
        const vec4 v(uniform(random), uniform(random), uniform(random), uniform(random));
        const vec4 d = unpackUnorm4x16(packUnorm4x16(v));
        for (int c = 0; c < 4; ++c) EXPECT_LE(std::abs(d[c] - v[c]), 0.5f / 65535.0f + 1e-7f);
    }
    EXPECT_EQ(unpackUnorm4x16(packUnorm4x16(vec4(0.0f, 1.0f, -3.0f, 9.0f))), vec4(0.0f, 1.0f, 0.0f, 1.0f));
}

// Half floats: 2^-11 relative (the RGBA16F target's), the maximum exact, nothing infinite.
TEST(GBufferPackingTest, EmissionKeepsHalfFloatPrecision) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> exponent(-14.0f, 15.9f);
    for (int i = 0; i < 10000; ++i) {
        const vec3 v(std::exp2(exponent(random)), std::exp2(exponent(random)), std::exp2(exponent(random)));
        const vec3 d = unpackHalf3(packHalf3(v));
        for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(d[c] - v[c]), v[c] * std::exp2(-11.0f)) << v[c];
    }
    const float inf = std::numeric_limits<float>::infinity();
    const vec3 extreme = unpackHalf3(packHalf3(vec3(inf, MAX_EMISSION_GBUFFER, -5.0f)));
    EXPECT_EQ(extreme.x, MAX_EMISSION_GBUFFER);
    EXPECT_EQ(extreme.y, MAX_EMISSION_GBUFFER);
    EXPECT_EQ(extreme.z, 0.0f);
}

} // namespace
} // namespace nacre::shading
