#include "math/Barycentric.h"

#include <gtest/gtest.h>

namespace nacre::math {
namespace {

const glm::vec3 V0(1.0f, 0.0f, 2.0f);
const glm::vec3 V1(4.0f, 1.0f, 2.5f);
const glm::vec3 V2(0.5f, 3.0f, 1.0f);

TEST(BarycentricTest, RecoversKnownWeights) {
    const glm::vec3 weights[] = {
        {1, 0, 0},          {0, 1, 0}, {0, 0, 1}, {0.2f, 0.3f, 0.5f}, {1.0f / 3, 1.0f / 3, 1.0f / 3},
        {-0.5f, 1.2f, 0.3f}}; // the last one is outside: a negative weight
    for (const glm::vec3& w : weights) {
        const glm::vec3 x = w.x * V0 + w.y * V1 + w.z * V2;
        const std::optional<glm::vec3> l = barycentric(x, V0, V1, V2);
        ASSERT_TRUE(l.has_value());
        EXPECT_NEAR(l->x, w.x, 1e-5f);
        EXPECT_NEAR(l->y, w.y, 1e-5f);
        EXPECT_NEAR(l->z, w.z, 1e-5f);
        EXPECT_NEAR(l->x + l->y + l->z, 1.0f, 1e-5f);
    }
}

TEST(BarycentricTest, PointOffThePlaneGivesItsProjection) {
    const glm::vec3 normal = glm::normalize(glm::cross(V1 - V0, V2 - V0));
    const glm::vec3 inPlane = 0.25f * V0 + 0.25f * V1 + 0.5f * V2;
    const std::optional<glm::vec3> l = barycentric(inPlane + 3.0f * normal, V0, V1, V2);
    ASSERT_TRUE(l.has_value());
    EXPECT_NEAR(l->x, 0.25f, 1e-5f);
    EXPECT_NEAR(l->y, 0.25f, 1e-5f);
    EXPECT_NEAR(l->z, 0.5f, 1e-5f);
}

TEST(BarycentricTest, DegenerateTrianglesGiveNullopt) {
    const glm::vec3 p(1.0f, 2.0f, 3.0f);
    EXPECT_FALSE(barycentric(p, p, p, p).has_value());                                           // a point
    EXPECT_FALSE(barycentric(p, glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(2.0f)).has_value()); // collinear
    EXPECT_FALSE(barycentric(p, V0, V0, V2).has_value()); // repeated vertex
    // A thin but honest triangle (sine of its angle 1e-3) still works.
    EXPECT_TRUE(barycentric(p, glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(1.0f, 1e-3f, 0.0f))
                    .has_value());
}

} // namespace
} // namespace nacre::math
