// Guards anyPerpendicular, the G-buffer pass's fallback tangent: unit length and orthogonal to n for
// every unit n, the poles included (where naive cross products with a fixed axis vanish).
#include "shading/Vectors.h"

#include <gtest/gtest.h>
#include <random>

namespace nacre::shading {
namespace {

void expectPerpendicularUnit(vec3 n) {
    const vec3 t = anyPerpendicular(n);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f) << n.x << " " << n.y << " " << n.z;
    EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-5f) << n.x << " " << n.y << " " << n.z;
}

TEST(VectorsTest, PerpendicularUnitForRandomDirections) {
    std::mt19937 random(7);
    std::normal_distribution<float> gaussian;
    for (int i = 0; i < 10000; ++i) {
        vec3 n(gaussian(random), gaussian(random), gaussian(random));
        if (glm::length(n) < 1e-3f) continue;
        expectPerpendicularUnit(glm::normalize(n));
    }
}

TEST(VectorsTest, PerpendicularUnitAtThePolesAndAxes) {
    for (vec3 n : {vec3(0, 0, 1), vec3(0, 0, -1), vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0),
                   vec3(0, -1, 0), glm::normalize(vec3(1e-7f, 0.0f, -1.0f))})
        expectPerpendicularUnit(n);
}

} // namespace
} // namespace nacre::shading
