#include "math/LookAt.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace nacre::math {
namespace {

void expectOrthonormalAndFinite(const glm::mat4& view) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(view[c][r])) << c << "," << r;
    }
    const glm::mat3 rotation(view);
    const glm::mat3 product = glm::transpose(rotation) * rotation;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
    }
    EXPECT_NEAR(glm::determinant(rotation), 1.0f, 1e-5f); // a rotation, not a reflection
}

TEST(LookAtTest, MatchesGlmForAnOrdinaryCamera) {
    const glm::vec3 eye(1.0f, 2.0f, 5.0f), target(-1.0f, 0.5f, 0.0f), up(0.0f, 1.0f, 0.0f);
    const glm::mat4 ours = lookAt(eye, target, up);
    const glm::mat4 reference = glm::lookAtRH(eye, target, up);
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(ours[c][r], reference[c][r], 1e-5f);
    }
    // The target is straight ahead: on the view's -z axis.
    const glm::vec4 t = ours * glm::vec4(target, 1.0f);
    EXPECT_NEAR(t.x, 0.0f, 1e-5f);
    EXPECT_NEAR(t.y, 0.0f, 1e-5f);
    EXPECT_NEAR(t.z, -glm::length(target - eye), 1e-5f);
}

TEST(LookAtTest, UpParallelToViewDirectionStaysOrthonormal) {
    const glm::vec3 eye(0.0f, 10.0f, 0.0f), target(0.0f, 0.0f, 0.0f);
    for (const glm::vec3 up :
         {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(0, 1e-9f, 0), glm::vec3(0.0f)}) {
        const glm::mat4 view = lookAt(eye, target, up);
        expectOrthonormalAndFinite(view);
        const glm::vec4 t = view * glm::vec4(target, 1.0f);
        EXPECT_NEAR(t.x, 0.0f, 1e-5f);
        EXPECT_NEAR(t.y, 0.0f, 1e-5f);
        EXPECT_NEAR(t.z, -10.0f, 1e-5f);
    }
}

TEST(LookAtTest, EyeOnTargetLooksDownMinusZ) {
    const glm::mat4 view = lookAt(glm::vec3(1.0f), glm::vec3(1.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    expectOrthonormalAndFinite(view);
    EXPECT_NEAR(view[2][2], 1.0f, 1e-6f); // camera -z is world -z: identity rotation
}

} // namespace
} // namespace nacre::math
