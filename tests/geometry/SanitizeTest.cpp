#include "geometry/Sanitize.h"

#include "GeometryTestSupport.h"

#include <limits>

namespace nacre::test {
namespace {

TEST(Sanitize, BrokenNormalsBecomeTheFaceNormal) {
    scene::Primitive quad = uprightQuad();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    quad.normals = {{nan, 0, 0}, {0, 0, 0}, {0, 0, 2}, {0, 0, 1}};
    const auto counts = geometry::sanitizeVertexData(quad);
    EXPECT_EQ(counts.normalsReplaced, 2u);
    EXPECT_EQ(counts.tangentsReplaced, 0u);
    for (const auto& n : quad.normals) expectNear(n, glm::vec3(0, 0, 1)); // also normalizes (0, 0, 2)
}

TEST(Sanitize, BrokenTangentsBecomePerpendicularToTheNormal) {
    scene::Primitive quad = uprightQuad();
    const float inf = std::numeric_limits<float>::infinity();
    quad.tangents = {{0, 0, 0, 1}, {inf, 0, 0, 1}, {0, 0, 1, -1}, {2, 0, 0, 0}};
    const auto counts = geometry::sanitizeVertexData(quad);
    EXPECT_EQ(counts.tangentsReplaced, 3u); // zero, infinite, along the normal
    EXPECT_EQ(counts.handednessReplaced, 1u);
    EXPECT_EQ(counts.total(), 4u);
    for (std::size_t v = 0; v < 4; ++v) {
        expectUnitAndFinite(glm::vec3(quad.tangents[v]));
        EXPECT_NEAR(glm::dot(glm::vec3(quad.tangents[v]), quad.normals[v]), 0.0f, 1e-6f);
    }
    EXPECT_EQ(quad.tangents[2].w, -1.0f);
    EXPECT_EQ(quad.tangents[3], glm::vec4(1, 0, 0, 1));
}

TEST(Sanitize, GoodDataIsLeftAsIs) {
    scene::Primitive quad = uprightQuad();
    quad.tangents.assign(4, glm::vec4(1, 0, 0, -1));
    const scene::Primitive before = quad;
    EXPECT_EQ(geometry::sanitizeVertexData(quad).total(), 0u);
    EXPECT_EQ(quad.normals, before.normals);
    EXPECT_EQ(quad.tangents, before.tangents);
}

} // namespace
} // namespace nacre::test
