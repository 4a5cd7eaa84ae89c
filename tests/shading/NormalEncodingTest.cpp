#include "shading/NormalEncoding.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace nacre::shading {
namespace {

constexpr float MAX_ROUND_TRIP_ERROR = 1e-6f;

float maxComponentError(const vec3& a, const vec3& b) {
    const vec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

std::vector<vec3> testVectors() {
    std::vector<vec3> vectors = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},     {-1, 0, 0},
                                 {0, 1, 0}, {0, -1, 0}, {0, 0, -0.0f}, {-0.0f, -0.0f, -1.0f}};
    for (int sx : {-1, 1}) {
        for (int sy : {-1, 1}) {
            for (int sz : {-1, 1}) vectors.push_back(glm::normalize(vec3(sx, sy, sz))); // octant centers
        }
    }
    std::mt19937 random(5);
    std::normal_distribution<float> gaussian;
    for (int i = 0; i < 100000; ++i) {
        const vec3 v(gaussian(random), gaussian(random), gaussian(random));
        if (glm::length(v) > 1e-3f) vectors.push_back(glm::normalize(v));
    }
    return vectors;
}

TEST(NormalEncodingTest, RoundTripsUnitVectors) {
    float worst = 0.0f;
    for (const vec3& n : testVectors()) {
        if (glm::length(n) < 0.5f) continue; // (0, 0, -0): tested below
        const vec2 e = octEncode(n);
        ASSERT_LE(std::abs(e.x), 1.0f);
        ASSERT_LE(std::abs(e.y), 1.0f);
        const vec3 back = octDecode(e);
        worst = std::max(worst, maxComponentError(back, n));
        ASSERT_LT(maxComponentError(back, n), MAX_ROUND_TRIP_ERROR) << n.x << " " << n.y << " " << n.z;
    }
    EXPECT_GT(worst, 0.0f); // the test did compare something inexact
}

TEST(NormalEncodingTest, DegenerateInputsDecodeToUnitVectors) {
    for (const vec3& n : {vec3(0.0f), vec3(0.0f, 0.0f, -0.0f), vec3(1e-30f, 0.0f, 0.0f)}) {
        const vec3 back = octDecode(octEncode(n));
        EXPECT_NEAR(glm::length(back), 1.0f, 1e-6f);
    }
    EXPECT_EQ(octDecode(octEncode(vec3(0.0f))), vec3(0.0f, 0.0f, -1.0f));
    // Codes outside [-1, 1]^2 (quantization overshoot) still decode to unit vectors.
    EXPECT_NEAR(glm::length(octDecode(vec2(1.5f, -3.0f))), 1.0f, 1e-6f);
    // The unscaled direction is kept.
    EXPECT_LT(maxComponentError(octDecode(octEncode(vec3(0.0f, 0.0f, -7.0f))), vec3(0.0f, 0.0f, -1.0f)),
              1e-7f);
}

} // namespace
} // namespace nacre::shading
