#include "GeometryTestSupport.h"
#include "geometry/Normals.h"

namespace nacre::test {
namespace {

TEST(FlatNormals, CubeGetsAxisAlignedOutwardUnitNormals) {
    scene::Primitive cube = indexedCube();
    geometry::generateFlatNormals(cube);
    ASSERT_EQ(cube.vertexCount(), 36u);
    EXPECT_TRUE(cube.indices.empty());
    ASSERT_EQ(cube.normals.size(), 36u);
    ASSERT_EQ(cube.texCoords.at(0).size(), 36u); // other attributes follow the corners
    for (std::size_t t = 0; t < 12; ++t) {
        const glm::vec3 n = cube.normals[3 * t];
        expectUnitAndFinite(n);
        // Axis-aligned: exactly one component is +-1.
        EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
        // Outward: the normal points the way the face's centre lies from the cube's centre.
        const glm::vec3 centre =
            (cube.positions[3 * t] + cube.positions[3 * t + 1] + cube.positions[3 * t + 2]) / 3.0f;
        EXPECT_GT(glm::dot(n, centre), 0.0f) << "triangle " << t;
        EXPECT_EQ(cube.normals[3 * t + 1], n);
        EXPECT_EQ(cube.normals[3 * t + 2], n);
    }
    EXPECT_EQ(cube.normals[0], glm::vec3(0, 0, -1));
}

TEST(FlatNormals, ZeroAreaTrianglesGetAStableFiniteNormal) {
    scene::Primitive degenerate;
    degenerate.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0},  // collinear
                            {3, 3, 3}, {3, 3, 3}, {3, 3, 3}}; // one point
    geometry::generateFlatNormals(degenerate);
    for (const auto& n : degenerate.normals) expectUnitAndFinite(n);
    EXPECT_NEAR(glm::dot(degenerate.normals[0], glm::vec3(1, 0, 0)), 0.0f,
                1e-6f); // perpendicular to the line
    EXPECT_EQ(degenerate.normals[3], glm::vec3(0, 0, 1));
    scene::Primitive again = degenerate;
    geometry::generateFlatNormals(again);
    EXPECT_EQ(again.normals, degenerate.normals); // stable
}

TEST(FlatNormals, NonIndexedInputKeepsItsVertices) {
    scene::Primitive triangle;
    triangle.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}; // clockwise seen from +Z
    triangle.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    geometry::generateFlatNormals(triangle);
    EXPECT_EQ(triangle.normals[0], glm::vec3(0, 0, -1));
    EXPECT_EQ(triangle.colors[1], glm::vec4(0, 1, 0, 1));
}

} // namespace
} // namespace nacre::test
