// Cameras (glTF 2.0 §3.10) and KHR_lights_punctual, with Nacre's attenuation extras.
#include "GltfWriter.h"

#include <gtest/gtest.h>

namespace nacre::test {
namespace {

using nacre::scene::Camera;
using nacre::scene::Light;

TEST(Camera, PerspectiveAndOrthographic) {
    GltfWriter writer;
    writer.push("cameras",
                {{"type", "perspective"},
                 {"name", "persp"},
                 {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", 1.5}, {"zfar", 100}}}});
    writer.push("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.2}}}});
    writer.push("cameras", {{"type", "orthographic"},
                            {"orthographic", {{"xmag", 2}, {"ymag", 3}, {"znear", 0.5}, {"zfar", 50}}}});
    writer.push("nodes", {{"camera", 2}, {"translation", {0, 0, 5}}});
    writer.push("nodes", {{"camera", 0}});
    writer.document["scenes"] = {{{"nodes", {0, 1}}}};
    const auto scene = writer.load(testFolder() / "cameras.gltf");
    ASSERT_EQ(scene.cameras.size(), 3u);
    const Camera& persp = scene.cameras[0];
    EXPECT_EQ(persp.type, Camera::Type::Perspective);
    EXPECT_EQ(persp.name, "persp");
    EXPECT_FLOAT_EQ(persp.yfov, 0.5f);
    EXPECT_FLOAT_EQ(*persp.aspectRatio, 1.5f);
    EXPECT_FLOAT_EQ(*persp.zfar, 100.0f);
    EXPECT_FALSE(scene.cameras[1].aspectRatio.has_value());
    EXPECT_FALSE(scene.cameras[1].zfar.has_value()); // infinite projection
    const Camera& ortho = scene.cameras[2];
    EXPECT_EQ(ortho.type, Camera::Type::Orthographic);
    EXPECT_FLOAT_EQ(ortho.xmag, 2.0f);
    EXPECT_FLOAT_EQ(ortho.ymag, 3.0f);
    EXPECT_FLOAT_EQ(*ortho.zfar, 50.0f);
    const auto flat = nacre::scene::flatten(scene, 0);
    ASSERT_EQ(flat.cameras.size(), 2u); // traversal order
    EXPECT_EQ(flat.cameras[0].camera, 2);
    EXPECT_EQ(flat.cameras[0].world[3], glm::dvec4(0, 0, 5, 1));
    EXPECT_EQ(flat.cameras[1].camera, 0);
}

Json lightsDocument(Json lights) {
    GltfWriter writer;
    writer.document["extensionsUsed"] = {"KHR_lights_punctual"};
    writer.document["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
    for (std::size_t i = 0; i < lights.size(); ++i)
        writer.push("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}});
    writer.document["scenes"] = {{{"nodes", Json::array()}}};
    for (std::size_t i = 0; i < lights.size(); ++i) writer.document["scenes"][0]["nodes"].push_back(i);
    return writer.document;
}

nacre::scene::Scene loadLights(Json lights) {
    GltfWriter writer;
    writer.document = lightsDocument(std::move(lights));
    return writer.load(testFolder() / "lights.gltf");
}

TEST(Light, PunctualTypesRangeAndSpotAngles) {
    const auto scene = loadLights(
        Json::array({{{"type", "directional"}, {"name", "sun"}, {"intensity", 3}, {"color", {1, 0.5, 0.25}}},
                     {{"type", "point"}, {"range", 10}},
                     {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
                     {{"type", "spot"}, {"spot", Json::object()}}}));
    ASSERT_EQ(scene.lights.size(), 4u);
    EXPECT_EQ(scene.lights[0].type, Light::Type::Directional);
    EXPECT_EQ(scene.lights[0].name, "sun");
    EXPECT_FLOAT_EQ(scene.lights[0].intensity, 3.0f);
    EXPECT_EQ(scene.lights[0].color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FALSE(scene.lights[0].range.has_value());
    EXPECT_EQ(scene.lights[1].type, Light::Type::Point);
    EXPECT_FLOAT_EQ(*scene.lights[1].range, 10.0f);
    EXPECT_EQ(scene.lights[1].color, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(scene.lights[1].intensity, 1.0f);
    EXPECT_EQ(scene.lights[2].type, Light::Type::Spot);
    EXPECT_FLOAT_EQ(scene.lights[2].innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(scene.lights[2].outerConeAngle, 0.6f);
    EXPECT_FLOAT_EQ(scene.lights[3].innerConeAngle, 0.0f); // spec defaults
    EXPECT_NEAR(scene.lights[3].outerConeAngle, 0.7853981634f, 1e-6f);
    const auto flat = nacre::scene::flatten(scene, 0);
    ASSERT_EQ(flat.lights.size(), 4u);
    EXPECT_EQ(flat.lights[2].light, 2);
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(Light, NacreAttenuationExtras) {
    const auto scene = loadLights(
        Json::array({{{"type", "point"}, {"extras", {{"nacre", {{"attenuation", {1, 0.09, 0.032}}}}}}},
                     {{"type", "point"}}}));
    ASSERT_TRUE(scene.lights[0].classicAttenuation.has_value());
    EXPECT_EQ(*scene.lights[0].classicAttenuation, glm::vec3(1, 0.09f, 0.032f));
    EXPECT_FALSE(scene.lights[1].classicAttenuation.has_value());
}

TEST(Light, MalformedAttenuationExtrasAreAnError) {
    GltfWriter writer;
    writer.document = lightsDocument(
        Json::array({{{"type", "point"}, {"extras", {{"nacre", {{"attenuation", {1, 2}}}}}}}}));
    const std::string message = loadErrorOf(writer.write(testFolder() / "attenuation.gltf"));
    EXPECT_NE(message.find("attenuation.gltf"), std::string::npos) << message;
    EXPECT_NE(message.find("lights[0].extras.nacre.attenuation"), std::string::npos) << message;
}

TEST(Light, SpotAnglesOutOfOrderAreAnError) {
    GltfWriter writer;
    writer.document = lightsDocument(
        Json::array({{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.8}, {"outerConeAngle", 0.4}}}}}));
    const std::string message = loadErrorOf(writer.write(testFolder() / "spot.gltf"));
    EXPECT_NE(message.find("lights[0].spot"), std::string::npos) << message;
}

} // namespace
} // namespace nacre::test
