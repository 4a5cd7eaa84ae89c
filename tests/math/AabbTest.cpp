#include "math/Aabb.h"

#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace nacre::math {
namespace {

TEST(AabbTest, StartsEmptyAndExpandsToThePoints) {
    Aabb box;
    EXPECT_TRUE(box.isEmpty());
    box.expand(glm::vec3(1.0f, -2.0f, 3.0f));
    EXPECT_FALSE(box.isEmpty());
    EXPECT_EQ(box.min, glm::vec3(1.0f, -2.0f, 3.0f));
    EXPECT_EQ(box.max, glm::vec3(1.0f, -2.0f, 3.0f));
    box.expand(glm::vec3(-1.0f, 0.0f, 5.0f));
    EXPECT_EQ(box.min, glm::vec3(-1.0f, -2.0f, 3.0f));
    EXPECT_EQ(box.max, glm::vec3(1.0f, 0.0f, 5.0f));
    EXPECT_TRUE(box.contains(glm::vec3(0.0f, -1.0f, 4.0f)));
    EXPECT_FALSE(box.contains(glm::vec3(0.0f, -1.0f, 6.0f)));

    Aabb merged;
    merged.expand(Aabb{}); // merging an empty box changes nothing
    EXPECT_TRUE(merged.isEmpty());
    merged.expand(box);
    EXPECT_EQ(merged.min, box.min);
    EXPECT_EQ(merged.max, box.max);
}

TEST(AabbTest, ArvoTransformEqualsTheBoxOfTheTransformedCorners) {
    const Aabb box = Aabb::fromMinMax(glm::vec3(-1.0f, 0.5f, -2.0f), glm::vec3(2.0f, 1.5f, 3.0f));
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(4.0f, -3.0f, 1.0f));
    m = glm::rotate(m, 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f)));
    m = glm::scale(m, glm::vec3(2.0f, -0.5f, 1.5f)); // includes a mirror

    Aabb corners;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                               (i & 4) ? box.max.z : box.min.z);
        corners.expand(glm::vec3(m * glm::vec4(corner, 1.0f)));
    }
    const Aabb transformed = transformAabb(box, m);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(transformed.min[axis], corners.min[axis], 1e-5f);
        EXPECT_NEAR(transformed.max[axis], corners.max[axis], 1e-5f);
    }
}

TEST(AabbTest, TransformOfEmptyStaysEmpty) {
    EXPECT_TRUE(transformAabb(Aabb{}, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f))).isEmpty());
}

} // namespace
} // namespace nacre::math
