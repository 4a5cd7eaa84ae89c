#include "geometry/PrepareForRendering.h"

#include "GeometryTestSupport.h"

namespace nacre::test {
namespace {

scene::Scene normalMappedScene(int normalTexCoord) {
    scene::Scene scene;
    scene.images.push_back({"n", 1, 1, {128, 128, 255, 255}});
    scene.textures.push_back({0, -1});
    scene::Material material;
    material.normalTexture.texture = 0;
    material.normalTexture.texCoord = normalTexCoord;
    scene.materials.push_back(material);
    scene::Primitive quad = uprightQuad();
    quad.normals.clear();
    quad.material = 0;
    scene.meshes.push_back({"quad", {quad}, {}});
    scene::Primitive plain = uprightQuad(); // default material: no tangents needed
    scene.meshes[0].primitives.push_back(plain);
    return scene;
}

TEST(PrepareForRendering, FlatNormalsThenTangentsForNormalMappedPrimitives) {
    scene::Scene scene = normalMappedScene(0);
    const auto report = geometry::prepareForRendering(scene);
    EXPECT_EQ(report.flatNormalPrimitives, 1u);
    EXPECT_EQ(report.tangentPrimitives, 1u);
    const scene::Primitive& quad = scene.meshes[0].primitives[0];
    ASSERT_EQ(quad.normals.size(), quad.vertexCount());
    ASSERT_EQ(quad.tangents.size(), quad.vertexCount());
    for (const auto& t : quad.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
    EXPECT_TRUE(scene.meshes[0].primitives[1].tangents.empty());
    EXPECT_TRUE(report.warnings.empty());
}

TEST(PrepareForRendering, MissingNormalMapUvSetIsAWarning) {
    scene::Scene scene = normalMappedScene(2);
    const auto report = geometry::prepareForRendering(scene);
    ASSERT_EQ(report.warnings.size(), 1u);
    EXPECT_NE(report.warnings[0].find("TEXCOORD_2"), std::string::npos);
    EXPECT_NE(report.warnings[0].find("meshes[0].primitives[0]"), std::string::npos);
    EXPECT_EQ(scene.warnings, report.warnings);
}

TEST(PrepareForRendering, TextureTransformTexCoordOverrideChoosesTheSet) {
    scene::Scene scene = normalMappedScene(5);
    scene.materials[0].normalTexture.transform = scene::TextureTransform{};
    scene.materials[0].normalTexture.transform->texCoord = 0;
    EXPECT_EQ(geometry::prepareForRendering(scene).tangentPrimitives, 1u);
}

// KHR_materials_anisotropy's direction is the tangent's: an anisotropic material without a normal map
// gets tangents too (TEXCOORD_0 without an anisotropy texture); without any UV set, a warning.
TEST(PrepareForRendering, TangentsForAnisotropicPrimitives) {
    scene::Scene scene = normalMappedScene(0);
    scene.materials[0].normalTexture = {};
    scene.materials[0].anisotropyStrength = 0.5f;
    const auto report = geometry::prepareForRendering(scene);
    EXPECT_EQ(report.tangentPrimitives, 1u);
    const scene::Primitive& quad = scene.meshes[0].primitives[0];
    ASSERT_EQ(quad.tangents.size(), quad.vertexCount());
    EXPECT_TRUE(report.warnings.empty());

    scene::Scene noUv = normalMappedScene(0);
    noUv.materials[0].normalTexture = {};
    noUv.materials[0].anisotropyStrength = 0.5f;
    noUv.meshes[0].primitives[0].texCoords.clear();
    const auto warned = geometry::prepareForRendering(noUv);
    EXPECT_EQ(warned.tangentPrimitives, 0u);
    ASSERT_EQ(warned.warnings.size(), 1u);
    EXPECT_NE(warned.warnings[0].find("no anisotropy direction"), std::string::npos) << warned.warnings[0];
}

TEST(PrepareForRendering, RepairsAreCountedAndWarned) {
    scene::Scene scene;
    scene::Primitive quad = uprightQuad();
    quad.normals[1] = glm::vec3(0.0f);
    scene.meshes.push_back({"q", {quad}, {}});
    const auto report = geometry::prepareForRendering(scene);
    EXPECT_EQ(report.vectorsRepaired, 1u);
    ASSERT_EQ(report.warnings.size(), 1u);
    EXPECT_NE(report.warnings[0].find("1 normal(s)"), std::string::npos);
}

} // namespace
} // namespace nacre::test
