#pragma once
// Small meshes with known answers, and checks on vectors.

#include "scene/Scene.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {

inline void expectUnitAndFinite(const glm::vec3& v) {
    EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))
        << v.x << " " << v.y << " " << v.z;
    EXPECT_NEAR(glm::length(v), 1.0f, 1e-5f);
}

inline void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// The unit cube [-1, 1]^3 with 8 shared vertices and 12 counter-clockwise (outward) triangles.
inline scene::Primitive indexedCube() {
    scene::Primitive cube;
    for (int i = 0; i < 8; ++i)
        cube.positions.push_back({i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f});
    cube.indices = {0, 2, 3, 0, 3, 1,  // -Z
                    4, 5, 7, 4, 7, 6,  // +Z
                    0, 1, 5, 0, 5, 4,  // -Y
                    2, 6, 7, 2, 7, 3,  // +Y
                    0, 4, 6, 0, 6, 2,  // -X
                    1, 3, 7, 1, 7, 5}; // +X
    cube.texCoords.push_back(std::vector<glm::vec2>(8, glm::vec2(0.25f)));
    return cube;
}

// A unit quad facing +Z, mapped upright as glTF does it: the image's top row (v = 0) at the top (+Y).
inline scene::Primitive uprightQuad() {
    scene::Primitive quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.normals.assign(4, glm::vec3(0, 0, 1));
    quad.texCoords = {{{0, 1}, {1, 1}, {1, 0}, {0, 0}}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    return quad;
}

} // namespace nacre::test
