#include "geometry/Tangents.h"

#include "GeometryTestSupport.h"
#include "scene/Gltf.h"

#include <filesystem>
#include <stdexcept>

namespace nacre::test {
namespace {

void expectOrthogonalUnitTangents(const scene::Primitive& p) {
    ASSERT_EQ(p.tangents.size(), p.vertexCount());
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
        const glm::vec3 t(p.tangents[v]);
        expectUnitAndFinite(t);
        EXPECT_NEAR(glm::dot(t, p.normals[v]), 0.0f, 1e-5f) << "vertex " << v;
        EXPECT_TRUE(p.tangents[v].w == 1.0f || p.tangents[v].w == -1.0f);
    }
}

TEST(Tangents, UprightQuadHasPlusUTangentAndPositiveHandedness) {
    scene::Primitive quad = uprightQuad();
    geometry::generateTangents(quad);
    EXPECT_EQ(quad.vertexCount(), 4u);
    for (const auto& t : quad.tangents) {
        expectNear(glm::vec3(t), glm::vec3(1, 0, 0));
        EXPECT_EQ(t.w, 1.0f);
    }
}

TEST(Tangents, TangentFollowsTheUDirectionOnARotatedMapping) {
    scene::Primitive quad = uprightQuad();
    quad.texCoords[0] = {{1, 1}, {1, 0}, {0, 0}, {0, 1}}; // u grows along -Y
    geometry::generateTangents(quad);
    for (const auto& t : quad.tangents) expectNear(glm::vec3(t), glm::vec3(0, -1, 0));
}

// Two quads side by side sharing the edge x = 1; the right one is the mirror image of the left in U
// (a symmetric model painted once): the shared vertices 1 and 2 must split.
scene::Primitive mirroredQuads() {
    scene::Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
    p.normals.assign(6, glm::vec3(0, 0, 1));
    p.texCoords = {{{0, 1}, {1, 1}, {1, 0}, {0, 0}, {0, 1}, {0, 0}}};
    p.indices = {0, 1, 2, 0, 2, 3,  // left: u along +X
                 1, 4, 5, 1, 5, 2}; // right: u along -X (mirrored)
    return p;
}

TEST(Tangents, MirroredUvsGiveNegativeHandednessAndSplitTheSharedVertices) {
    scene::Primitive p = mirroredQuads();
    geometry::generateTangents(p);
    EXPECT_EQ(p.vertexCount(), 8u); // vertices 1 and 2 duplicated
    for (std::size_t c = 0; c < 6; ++c) {
        const glm::vec4 t = p.tangents[p.indices[c]];
        expectNear(glm::vec3(t), glm::vec3(1, 0, 0));
        EXPECT_EQ(t.w, 1.0f) << "left corner " << c;
    }
    for (std::size_t c = 6; c < 12; ++c) {
        const glm::vec4 t = p.tangents[p.indices[c]];
        expectNear(glm::vec3(t), glm::vec3(-1, 0, 0));
        EXPECT_EQ(t.w, -1.0f) << "right corner " << c;
        EXPECT_NE(p.indices[c], 1u);
        EXPECT_NE(p.indices[c], 2u);
    }
    // The copies carry the original's other attributes.
    EXPECT_EQ(p.positions[6], p.positions[1]);
    EXPECT_EQ(p.texCoords[0][7], p.texCoords[0][2]);
    expectOrthogonalUnitTangents(p);
}

TEST(Tangents, DegenerateUvsGiveAFiniteTangentPerpendicularToTheNormal) {
    scene::Primitive quad = uprightQuad();
    quad.texCoords[0].assign(4, glm::vec2(0.5f));
    quad.normals.assign(4, glm::normalize(glm::vec3(0, 1, 1)));
    geometry::generateTangents(quad);
    expectOrthogonalUnitTangents(quad);
}

TEST(Tangents, ZeroAreaTrianglesGiveFiniteUnitTangents) {
    scene::Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {4, 4, 4}, {4, 4, 4}, {4, 4, 4}};
    p.normals.assign(6, glm::vec3(0, 1, 0));
    p.texCoords = {{{0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0}, {0, 1}}};
    geometry::generateTangents(p);
    expectOrthogonalUnitTangents(p);
}

TEST(Tangents, MissingInputsAreReported) {
    scene::Primitive quad = uprightQuad();
    EXPECT_THROW(geometry::generateTangents(quad, 1), std::invalid_argument);
    quad.normals.clear();
    EXPECT_THROW(geometry::generateTangents(quad), std::invalid_argument);
}

TEST(Tangents, MatchTheTangentsExportedWithTheMirrorSampleModel) {
    const auto file = std::filesystem::path(NACRE_SHARED_ASSETS) / "gltf" / "NormalTangentMirrorTest" /
                      "glTF" / "NormalTangentMirrorTest.gltf";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "sample model absent: " << file;
    const auto scene = scene::loadGltf(file);
    const scene::Primitive& exported = scene.meshes.at(0).primitives.at(0);
    ASSERT_FALSE(exported.tangents.empty());
    scene::Primitive generated = exported;
    generated.tangents.clear();
    geometry::generateTangents(generated);
    std::size_t sameDirection = 0, sameSign = 0, negative = 0;
    for (std::size_t c = 0; c < exported.indices.size(); ++c) {
        const glm::vec4 a = exported.tangents[exported.indices[c]];
        const glm::vec4 b = generated.tangents[generated.indices[c]];
        sameDirection += glm::dot(glm::vec3(a), glm::vec3(b)) > 0.9f;
        sameSign += a.w == b.w;
        negative += b.w < 0.0f;
    }
    const double corners = static_cast<double>(exported.indices.size());
    EXPECT_GT(sameDirection / corners, 0.99);
    EXPECT_GT(sameSign / corners, 0.99);
    EXPECT_GT(negative, 0u); // the model does contain mirrored parts
}

} // namespace
} // namespace nacre::test
