#include "math/DoubleTransform.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace nacre::math {
namespace {

TEST(DoubleTransformTest, AppliesScaleThenRotationThenTranslation) {
    const glm::dvec3 t(1e7, -2.0, 3.5); // far from the origin: float would keep ~1 m of precision
    const glm::dquat r = glm::angleAxis(0.6, glm::normalize(glm::dvec3(0.3, 1.0, -0.2)));
    const glm::dvec3 s(2.0, 0.5, -1.0);
    const glm::dmat4 m = composeTrs(t, r, s);
    const glm::dvec3 p(0.25, -1.0, 4.0);
    const glm::dvec3 expected = t + r * (s * p);
    const glm::dvec3 got(m * glm::dvec4(p, 1.0));
    EXPECT_NEAR(got.x, expected.x, 1e-8);
    EXPECT_NEAR(got.y, expected.y, 1e-12);
    EXPECT_NEAR(got.z, expected.z, 1e-12);
    const glm::dmat4 reference =
        glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
    for (int c = 0; c < 4; ++c) {
        for (int row = 0; row < 4; ++row) EXPECT_NEAR(m[c][row], reference[c][row], 1e-9);
    }
}

TEST(DoubleTransformTest, NormalizesTheQuaternion) {
    const glm::dquat r = glm::angleAxis(1.1, glm::dvec3(0.0, 0.0, 1.0));
    const glm::dmat4 fromScaled = composeTrs(glm::dvec3(0.0), r * 1.001, glm::dvec3(1.0));
    const glm::dmat4 fromUnit = composeTrs(glm::dvec3(0.0), r, glm::dvec3(1.0));
    for (int c = 0; c < 4; ++c) {
        for (int row = 0; row < 4; ++row) EXPECT_NEAR(fromScaled[c][row], fromUnit[c][row], 1e-12);
    }
    EXPECT_EQ(composeTrs(glm::dvec3(0.0), glm::dquat(0.0, 0.0, 0.0, 0.0), glm::dvec3(1.0)), glm::dmat4(1.0));
}

} // namespace
} // namespace nacre::math
