#include "math/Frustum.h"

#include "math/LookAt.h"
#include "math/Projection.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::math {
namespace {

constexpr float FOV_Y = 1.2f;
constexpr float NEAR = 0.5f;
constexpr float FAR = 100.0f;

// A camera at (0, 0, 10) looking at the origin, square aspect.
glm::mat4 viewProjection(std::optional<float> far) {
    return perspectiveReversedZ(FOV_Y, 1.0f, NEAR, far) *
           lookAt(glm::vec3(0.0f, 0.0f, 10.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(FrustumTest, PlanesAreNormalizedAndFaceInward) {
    const Frustum frustum = frustumFromViewProjection(viewProjection(FAR));
    for (const Plane& plane : frustum.planes) {
        EXPECT_NEAR(glm::length(plane.normal), 1.0f, 1e-5f);
        EXPECT_GT(plane.signedDistance(glm::vec3(0.0f)), 0.0f); // the origin is in view
    }
    // Near plane at distance NEAR from the eye, facing away from it (towards -z).
    const Plane& nearPlane = frustum.planes[Frustum::Near];
    EXPECT_NEAR(nearPlane.signedDistance(glm::vec3(0.0f, 0.0f, 10.0f - NEAR)), 0.0f, 1e-4f);
    EXPECT_NEAR(nearPlane.normal.z, -1.0f, 1e-5f);
    const Plane& farPlane = frustum.planes[Frustum::Far];
    EXPECT_NEAR(farPlane.signedDistance(glm::vec3(0.0f, 0.0f, 10.0f - FAR)), 0.0f, 1e-2f);
    EXPECT_NEAR(farPlane.normal.z, 1.0f, 1e-5f);
}

TEST(FrustumTest, ClassifiesKnownPoints) {
    const Frustum frustum = frustumFromViewProjection(viewProjection(FAR));
    const float halfHeightAtOrigin = 10.0f * std::tan(FOV_Y / 2.0f);
    EXPECT_TRUE(frustum.contains(glm::vec3(0.0f)));
    EXPECT_TRUE(frustum.contains(glm::vec3(0.99f * halfHeightAtOrigin, 0.0f, 0.0f)));
    EXPECT_FALSE(frustum.contains(glm::vec3(1.01f * halfHeightAtOrigin, 0.0f, 0.0f)));
    EXPECT_FALSE(frustum.contains(glm::vec3(0.0f, -1.01f * halfHeightAtOrigin, 0.0f)));
    EXPECT_FALSE(frustum.contains(glm::vec3(0.0f, 0.0f, 10.0f - 0.9f * NEAR))); // before near
    EXPECT_TRUE(frustum.contains(glm::vec3(0.0f, 0.0f, 10.0f - 1.1f * NEAR)));
    EXPECT_FALSE(frustum.contains(glm::vec3(0.0f, 0.0f, 10.0f - 1.01f * FAR))); // beyond far
    EXPECT_FALSE(frustum.contains(glm::vec3(0.0f, 0.0f, 11.0f)));               // behind the eye
}

TEST(FrustumTest, ClassifiesKnownBoxes) {
    const Frustum frustum = frustumFromViewProjection(viewProjection(FAR));
    const auto cube = [](glm::vec3 c, float h) {
        return Aabb::fromMinMax(c - glm::vec3(h), c + glm::vec3(h));
    };
    EXPECT_EQ(frustum.classify(cube(glm::vec3(0.0f), 1.0f)), Containment::Inside);
    EXPECT_EQ(frustum.classify(cube(glm::vec3(100.0f, 0.0f, 0.0f), 1.0f)), Containment::Outside);
    EXPECT_EQ(frustum.classify(cube(glm::vec3(0.0f, 0.0f, 20.0f), 1.0f)), Containment::Outside); // behind
    const float edge = 10.0f * std::tan(FOV_Y / 2.0f);
    EXPECT_EQ(frustum.classify(cube(glm::vec3(edge, 0.0f, 0.0f), 1.0f)), Containment::Intersecting);
    EXPECT_EQ(frustum.classify(cube(glm::vec3(0.0f, 0.0f, 10.0f - FAR), 1.0f)), Containment::Intersecting);
    EXPECT_EQ(frustum.classify(Aabb{}), Containment::Outside);
}

TEST(FrustumTest, InfiniteFarPlaneKeepsEverythingAheadInside) {
    const Frustum frustum = frustumFromViewProjection(viewProjection(std::nullopt));
    EXPECT_EQ(frustum.planes[Frustum::Far].normal, glm::vec3(0.0f));
    EXPECT_TRUE(frustum.contains(glm::vec3(0.0f, 0.0f, -1e7f)));
    EXPECT_FALSE(frustum.contains(glm::vec3(0.0f, 0.0f, 11.0f)));
    for (const Plane& plane : frustum.planes) {
        EXPECT_TRUE(std::isfinite(plane.d));
        EXPECT_TRUE(std::isfinite(plane.normal.x) && std::isfinite(plane.normal.y) &&
                    std::isfinite(plane.normal.z));
    }
}

} // namespace
} // namespace nacre::math
