#include "GeometryTestSupport.h"
#include "geometry/Normals.h"

#include <numbers>

namespace nacre::test {
namespace {

// Three triangles around the origin, each with its own copy of the origin vertex (so the weld by
// position is exercised):
//   A: normal +Z, angle 90 degrees, area 1      B: normal +Y, angle 90 degrees, area 0.5
//   C: normal +Z, angle 45 degrees, area 0.5
scene::Primitive fan() {
    scene::Primitive p;
    p.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0},  // A
                   {0, 0, 0}, {0, 0, 1}, {1, 0, 0},  // B
                   {0, 0, 0}, {1, 0, 0}, {1, 1, 0}}; // C
    return p;
}

glm::vec3 originNormal(geometry::NormalWeighting weighting) {
    scene::Primitive p = fan();
    geometry::computeSmoothNormals(p, weighting);
    EXPECT_EQ(p.normals[0], p.normals[3]); // welded
    EXPECT_EQ(p.normals[0], p.normals[6]);
    return p.normals[0];
}

TEST(SmoothNormals, UniformAveragesUnitFaceNormals) {
    expectNear(originNormal(geometry::NormalWeighting::Uniform), glm::normalize(glm::vec3(0, 1, 2)));
}

TEST(SmoothNormals, AngleWeighted) {
    const float half = std::numbers::pi_v<float> / 2, quarter = std::numbers::pi_v<float> / 4;
    expectNear(originNormal(geometry::NormalWeighting::Angle),
               glm::normalize(glm::vec3(0, half, half + quarter)));
}

TEST(SmoothNormals, AreaWeighted) {
    expectNear(originNormal(geometry::NormalWeighting::Area),
               glm::normalize(glm::vec3(0, 1 * 0.5f, 1 + 0.5f)));
}

TEST(SmoothNormals, IsolatedAndDegenerateVerticesStayFinite) {
    scene::Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 5, 5}}; // a zero-area triangle and an unused vertex
    p.indices = {0, 1, 2};
    geometry::computeSmoothNormals(p, geometry::NormalWeighting::Angle);
    for (const auto& n : p.normals) expectUnitAndFinite(n);
}

TEST(SmoothNormals, CubeCornersPointDiagonally) {
    scene::Primitive cube = indexedCube();
    geometry::computeSmoothNormals(cube, geometry::NormalWeighting::Angle);
    // Every corner sees three faces at 90 degrees in total per face: the diagonal.
    for (std::size_t v = 0; v < 8; ++v) expectNear(cube.normals[v], glm::normalize(cube.positions[v]));
}

} // namespace
} // namespace nacre::test
