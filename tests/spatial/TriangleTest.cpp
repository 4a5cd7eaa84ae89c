// The course's ray-triangle intersection (Moller-Trumbore) on known cases.

#include "math/Barycentric.h"
#include "spatial/TriangleBvh.h"

#include <gtest/gtest.h>

namespace nacre::spatial {
namespace {

const glm::vec3 P0(0.0f, 0.0f, 0.0f), P1(2.0f, 0.0f, 0.0f), P2(0.0f, 2.0f, 0.0f); // CCW seen from +Z
constexpr float INF = std::numeric_limits<float>::infinity();

std::optional<TriangleIntersection> shoot(glm::vec3 o, glm::vec3 w,
                                          FaceCulling culling = FaceCulling::BackFaces) {
    return intersectTriangle(o, w, P0, P1, P2, 0.0f, INF, culling);
}

TEST(TriangleTest, HitInsideGivesDistanceAndWeights) {
    const auto hit = shoot({0.5f, 0.5f, 3.0f}, {0.0f, 0.0f, -1.0f});
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 3.0f);
    EXPECT_TRUE(hit->frontFace);
    // x = 0.5, y = 0.5: weights (0.5, 0.25, 0.25) of p0, p1, p2, as math::barycentric says.
    EXPECT_NEAR(hit->barycentric.x, 0.5f, 1e-6f);
    EXPECT_NEAR(hit->barycentric.y, 0.25f, 1e-6f);
    EXPECT_NEAR(hit->barycentric.z, 0.25f, 1e-6f);
    const auto reference = math::barycentric({0.5f, 0.5f, 0.0f}, P0, P1, P2);
    ASSERT_TRUE(reference);
    EXPECT_NEAR(glm::length(*reference - hit->barycentric), 0.0f, 1e-6f);
}

TEST(TriangleTest, NonUnitDirectionScalesT) {
    const auto hit = shoot({0.5f, 0.5f, 3.0f}, {0.0f, 0.0f, -2.0f});
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 1.5f);
}

TEST(TriangleTest, BackFacesCulledOnlyWhenAsked) {
    EXPECT_FALSE(shoot({0.5f, 0.5f, -3.0f}, {0.0f, 0.0f, 1.0f}));
    const auto twoSided = shoot({0.5f, 0.5f, -3.0f}, {0.0f, 0.0f, 1.0f}, FaceCulling::None);
    ASSERT_TRUE(twoSided);
    EXPECT_FALSE(twoSided->frontFace);
    EXPECT_FLOAT_EQ(twoSided->t, 3.0f);
}

TEST(TriangleTest, MissesOutsideBehindAndBeyond) {
    EXPECT_FALSE(shoot({1.5f, 1.5f, 3.0f}, {0.0f, 0.0f, -1.0f}));                   // beyond the hypotenuse
    EXPECT_FALSE(shoot({-0.1f, 0.5f, 3.0f}, {0.0f, 0.0f, -1.0f}));                  // left of p0p2
    EXPECT_FALSE(shoot({0.5f, 0.5f, 3.0f}, {0.0f, 0.0f, 1.0f}, FaceCulling::None)); // behind the origin
    EXPECT_FALSE(intersectTriangle({0.5f, 0.5f, 3.0f}, {0.0f, 0.0f, -1.0f}, P0, P1, P2, 0.0f, 2.9f,
                                   FaceCulling::None));
    EXPECT_TRUE(intersectTriangle({0.5f, 0.5f, 3.0f}, {0.0f, 0.0f, -1.0f}, P0, P1, P2, 0.0f, 3.0f,
                                  FaceCulling::None));
}

TEST(TriangleTest, ThroughVerticesAndEdgesHits) {
    for (const glm::vec3& target : {P0, P1, P2, 0.5f * (P0 + P1), 0.5f * (P1 + P2), 0.5f * (P0 + P2)}) {
        const auto hit = shoot(target + glm::vec3(0.0f, 0.0f, 4.0f), {0.0f, 0.0f, -1.0f});
        ASSERT_TRUE(hit) << target.x << ", " << target.y;
        EXPECT_FLOAT_EQ(hit->t, 4.0f);
        const glm::vec3 point = hit->barycentric.x * P0 + hit->barycentric.y * P1 + hit->barycentric.z * P2;
        EXPECT_NEAR(glm::length(point - target), 0.0f, 1e-6f);
    }
}

TEST(TriangleTest, ParallelRaysMiss) {
    // In the triangle's plane, across it and along an edge; and above the plane.
    EXPECT_FALSE(shoot({-1.0f, 0.5f, 0.0f}, {1.0f, 0.0f, 0.0f}, FaceCulling::None));
    EXPECT_FALSE(shoot({-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, FaceCulling::None)); // along the edge p0p1
    EXPECT_FALSE(shoot({-1.0f, 0.5f, 1.0f}, {1.0f, 0.0f, 0.0f}, FaceCulling::None));
    // Almost parallel (1e-8 rad): inside the PARALLEL_EPSILON band.
    EXPECT_FALSE(shoot({-1.0f, 0.5f, 1e-8f}, {1.0f, 0.0f, -1e-8f}, FaceCulling::None));
}

TEST(TriangleTest, DegenerateTrianglesNeverHit) {
    const glm::vec3 w(0.0f, 0.0f, -1.0f);
    EXPECT_FALSE(intersectTriangle({0.5f, 0.0f, 1.0f}, w, P0, P1, P1, 0.0f, INF,
                                   FaceCulling::None)); // repeated vertex
    EXPECT_FALSE(intersectTriangle({0.5f, 0.0f, 1.0f}, w, P0, 0.5f * P1, P1, 0.0f, INF,
                                   FaceCulling::None)); // collinear
    EXPECT_FALSE(
        intersectTriangle({0.0f, 0.0f, 1.0f}, w, P0, P0, P0, 0.0f, INF, FaceCulling::None)); // a point
}

} // namespace
} // namespace nacre::spatial
