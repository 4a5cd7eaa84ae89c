// Nodes (glTF 2.0 §3.5): TRS and matrix local transforms, hierarchies composed in double, several
// scenes, and flatten().
#include "GltfWriter.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <stdexcept>

namespace nacre::test {
namespace {

void expectNear(const glm::dmat4& actual, const glm::dmat4& expected, double tolerance = 1e-12) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "column " << c << " row " << r;
}

TEST(Hierarchy, TrsIsTranslationTimesRotationTimesScale) {
    GltfWriter writer;
    const int node = writer.addMeshNode(trianglePrimitive(writer));
    const double s = std::sqrt(0.5); // 90 degrees about +Z: (x, y, z, w) = (0, 0, s, s)
    writer.document["nodes"][node].update(
        {{"translation", {1, 2, 3}}, {"rotation", {0, 0, s, s}}, {"scale", {2, 3, 4}}});
    const auto scene = writer.load(testFolder() / "trs.gltf");
    glm::dmat4 expected = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3));
    expected = glm::rotate(expected, std::acos(-1.0) / 2, glm::dvec3(0, 0, 1));
    expected = glm::scale(expected, glm::dvec3(2, 3, 4));
    expectNear(scene.nodes[0].local, expected);
}

TEST(Hierarchy, MatrixIsColumnMajor) {
    GltfWriter writer;
    const int node = writer.addMeshNode(trianglePrimitive(writer));
    writer.document["nodes"][node]["matrix"] = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 20, 30, 1};
    const auto scene = writer.load(testFolder() / "matrix.gltf");
    EXPECT_EQ(scene.nodes[0].local[3], glm::dvec4(10, 20, 30, 1));
    EXPECT_EQ(scene.nodes[0].local[0], glm::dvec4(2, 0, 0, 0));
}

TEST(Hierarchy, WorldTransformsComposeParentFirstInDouble) {
    GltfWriter writer;
    const int child = writer.addMeshNode(trianglePrimitive(writer));
    writer.document["scenes"][0]["nodes"] = Json::array();
    // Far from the origin: a float world matrix would lose the 0.25.
    writer.document["nodes"][child]["translation"] = {0.25, 0, 0};
    writer.push("nodes", {{"translation", {1.0e8, 0, 0}}, {"children", {child}}, {"scale", {1, 1, 1}}});
    writer.document["scenes"][0]["nodes"].push_back(1);
    const auto scene = writer.load(testFolder() / "hierarchy.gltf");
    const auto flat = nacre::scene::flatten(scene, 0);
    ASSERT_EQ(flat.meshes.size(), 1u);
    EXPECT_EQ(flat.meshes[0].node, child);
    EXPECT_EQ(flat.meshes[0].world[3].x, 1.0e8 + 0.25);
    EXPECT_EQ(flat.boundsMin.x, 1.0e8 + 0.25);
    EXPECT_EQ(flat.boundsMax.x, 1.0e8 + 1.25);
}

TEST(Hierarchy, FlattenBoundsAreConservativeUnderRotation) {
    GltfWriter writer;
    const int node = writer.addMeshNode(trianglePrimitive(writer));
    const double s = std::sqrt(0.5);
    writer.document["nodes"][node]["rotation"] = {0, 0, s, s}; // +X -> +Y
    const auto flat = nacre::scene::flatten(writer.load(testFolder() / "rotated.gltf"), 0);
    EXPECT_NEAR(flat.boundsMin.x, -1.0, 1e-12);
    EXPECT_NEAR(flat.boundsMax.y, 1.0, 1e-12);
    EXPECT_NEAR(flat.boundsMax.x, 0.0, 1e-12);
}

TEST(Hierarchy, SeveralScenesAndTheDefaultScene) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    writer.push("nodes", {{"mesh", 0}, {"translation", {5, 0, 0}}});
    writer.push("nodes", {{"mesh", 0}, {"translation", {9, 0, 0}}});
    writer.document["scenes"] = {{{"name", "first"}, {"nodes", {0}}},
                                 {{"name", "second"}, {"nodes", {1, 2}}}};
    writer.document["scene"] = 1;
    const auto scene = writer.load(testFolder() / "scenes.gltf");
    ASSERT_EQ(scene.scenes.size(), 2u);
    EXPECT_EQ(scene.defaultScene, 1);
    EXPECT_EQ(scene.scenes[1].name, "second");
    EXPECT_EQ(nacre::scene::flatten(scene, 0).meshes.size(), 1u);
    const auto second = nacre::scene::flatten(scene, 1);
    ASSERT_EQ(second.meshes.size(), 2u);
    EXPECT_EQ(second.sceneIndex, 1);
    EXPECT_EQ(second.boundsMax.x, 10.0);
}

TEST(Hierarchy, DefaultSceneIsZeroWhenTheFileNamesNone) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    EXPECT_EQ(writer.load(testFolder() / "noscene.gltf").defaultScene, 0);
}

TEST(Hierarchy, FlattenRejectsABadSceneIndexWithAMessage) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    const auto scene = writer.load(testFolder() / "one.gltf");
    try {
        nacre::scene::flatten(scene, 3);
        FAIL() << "no exception";
    } catch (const std::out_of_range& error) {
        EXPECT_NE(std::string(error.what()).find("scene index 3"), std::string::npos) << error.what();
    }
    EXPECT_THROW(nacre::scene::flatten(scene, -1), std::out_of_range);
}

TEST(Hierarchy, EmptySceneHasInvertedBounds) {
    GltfWriter writer;
    writer.document["scenes"] = {{{"nodes", Json::array()}}};
    const auto flat = nacre::scene::flatten(writer.load(testFolder() / "empty.gltf"), 0);
    EXPECT_TRUE(flat.meshes.empty());
    EXPECT_GT(flat.boundsMin.x, flat.boundsMax.x);
}

TEST(Hierarchy, FileWithoutScenesGetsOneOfItsRootNodes) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    writer.document.erase("scenes");
    const auto scene = writer.load(testFolder() / "library.gltf");
    ASSERT_EQ(scene.scenes.size(), 1u);
    EXPECT_EQ(scene.scenes[0].nodes, std::vector<int>{0});
    EXPECT_FALSE(scene.warnings.empty());
}

TEST(Hierarchy, FlattenOfAHandMadeCycleThrowsInsteadOfRecursingForever) {
    nacre::scene::Scene scene;
    scene.nodes.resize(2);
    scene.nodes[0].children = {1};
    scene.nodes[1].children = {0};
    scene.scenes.push_back({"loop", {0}});
    EXPECT_THROW(nacre::scene::flatten(scene, 0), std::invalid_argument);
}

} // namespace
} // namespace nacre::test
