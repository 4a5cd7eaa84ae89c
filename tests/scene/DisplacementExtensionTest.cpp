// NACRE_materials_displacement and NACRE_texture_procedural as the loader reads them (docs/displacement.md).
#include "GltfWriter.h"

#include <gtest/gtest.h>

namespace nacre::test {
namespace {

using scene::Displacement;

std::string pngDataUri() {
    return "data:image/png;base64," + base64(tinyPng());
}

GltfWriter writerWith(Json materialExtensions, bool required = false) {
    GltfWriter writer;
    writer.push("images", {{"uri", pngDataUri()}});
    writer.push("textures", {{"source", 0}});
    writer.document["materials"] = Json::array({{{"extensions", std::move(materialExtensions)}}});
    writer.document["extensionsUsed"] = {"NACRE_materials_displacement", "NACRE_texture_procedural"};
    if (required) writer.document["extensionsRequired"] = {"NACRE_materials_displacement"};
    return writer;
}

TEST(DisplacementExtension, EveryFieldIsRead) {
    GltfWriter writer = writerWith({{"NACRE_materials_displacement",
                                     {{"texture", {{"index", 0}, {"texCoord", 1}}},
                                      {"factor", 0.25},
                                      {"offset", -0.125},
                                      {"subdivisions", 3},
                                      {"scheme", "linear"},
                                      {"normals", "area"}}}},
                                   true);
    const scene::Scene scene = writer.load(testFolder() / "full.gltf");
    ASSERT_TRUE(scene.materials[0].displacement);
    const Displacement& d = *scene.materials[0].displacement;
    EXPECT_EQ(d.texture.texture, 0);
    EXPECT_EQ(d.texture.texCoord, 1);
    EXPECT_FALSE(d.procedural);
    EXPECT_FLOAT_EQ(d.factor, 0.25f);
    EXPECT_FLOAT_EQ(d.offset, -0.125f);
    EXPECT_EQ(d.subdivisions, 3);
    EXPECT_EQ(d.scheme, Displacement::Scheme::Linear);
    EXPECT_EQ(d.normals, Displacement::Normals::Area);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

TEST(DisplacementExtension, ProceduralHeightAndDefaults) {
    GltfWriter writer = writerWith(
        {{"NACRE_materials_displacement",
          {{"procedural",
            {{"type", "perlin"}, {"frequency", 6}, {"octaves", 5}, {"seed", 1234567}, {"texCoord", 1}}}}}});
    const scene::Scene scene = writer.load(testFolder() / "procedural.gltf");
    const Displacement& d = *scene.materials[0].displacement;
    ASSERT_TRUE(d.procedural);
    EXPECT_FLOAT_EQ(d.procedural->frequency, 6.0f);
    EXPECT_EQ(d.procedural->octaves, 5);
    EXPECT_EQ(d.procedural->seed, 1234567u);
    EXPECT_FALSE(d.texture.present());
    EXPECT_EQ(d.texture.texCoord, 1);
    EXPECT_FLOAT_EQ(d.factor, 1.0f);
    EXPECT_FLOAT_EQ(d.offset, 0.0f);
    EXPECT_EQ(d.subdivisions, 0);
    EXPECT_EQ(d.scheme, Displacement::Scheme::Loop);
    EXPECT_EQ(d.normals, Displacement::Normals::Angle);
}

TEST(DisplacementExtension, AMaterialWithoutItHasNone) {
    GltfWriter writer;
    writer.document["materials"] = Json::array({Json::object()});
    const scene::Scene scene = writer.load(testFolder() / "plain.gltf");
    EXPECT_FALSE(scene.materials[0].displacement);
    EXPECT_FALSE(scene.materials[0].proceduralBaseColor);
    EXPECT_FALSE(scene.materials[0].proceduralRoughness);
}

TEST(DisplacementExtension, InvalidValuesAreLoadErrorsNamingThePlace) {
    const std::string where = "(materials[0].extensions.NACRE_materials_displacement";
    const std::vector<std::pair<Json, std::string>> cases = {
        {Json::object(), "needs a height source: 'texture' or 'procedural' " + where + ")"},
        {{{"texture", {{"index", 0}}}, {"procedural", {{"type", "perlin"}}}},
         "give either 'texture' or 'procedural', not both"},
        {{{"texture", {{"index", 3}}}},
         "texture index 3 out of range (1 textures) " + where + ".texture.index)"},
        {{{"texture", {{"index", 0}}}, {"subdivisions", -1}},
         "subdivisions must be 0..12 " + where + ".subdivisions)"},
        {{{"texture", {{"index", 0}}}, {"subdivisions", 13}}, "subdivisions must be 0..12"},
        {{{"texture", {{"index", 0}}}, {"subdivisions", 1.5}}, "'subdivisions' is not an integer"},
        {{{"texture", {{"index", 0}}}, {"scheme", "catmull-clark"}},
         "scheme \"catmull-clark\" is neither \"loop\" nor \"linear\""},
        {{{"texture", {{"index", 0}}}, {"normals", "max"}}, "normals \"max\" is not uniform, angle or area"},
        {{{"texture", {{"index", 0}}}, {"factor", "big"}}, "'factor' is not a number"},
        {{{"texture", {{"index", 0}}}, {"factor", 1e300}}, "factor is not a finite float"},
        {{{"procedural", {{"type", "worley"}}}},
         "procedural type \"worley\" is not supported (\"perlin\") " + where + ".procedural.type)"},
        {{{"procedural", {{"frequency", 2}}}}, "procedural has no 'type'"},
        {{{"procedural", {{"type", "perlin"}, {"octaves", 0}}}}, "octaves must be 1..16"},
        {{{"procedural", {{"type", "perlin"}, {"frequency", 0}}}}, "frequency must be in (0, 1e6]"},
        {{{"procedural", {{"type", "perlin"}, {"seed", -1}}}}, "seed must be an integer in [0, 2^32)"},
        {{{"procedural", {{"type", "perlin"}, {"texCoord", -1}}}}, "negative texCoord"},
    };
    for (const auto& [extension, expected] : cases) {
        GltfWriter writer = writerWith({{"NACRE_materials_displacement", extension}});
        const std::string error = loadErrorOf(writer.write(testFolder() / "bad.gltf"));
        EXPECT_NE(error.find(expected), std::string::npos) << extension.dump() << "\n  gave: " << error;
    }
}

TEST(ProceduralTextureExtension, BaseColorAndRoughnessAreRead) {
    GltfWriter writer =
        writerWith({{"NACRE_texture_procedural",
                     {{"baseColor",
                       {{"type", "perlin"},
                        {"frequency", 3},
                        {"octaves", 2},
                        {"seed", 4},
                        {"resolution", 128},
                        {"low", {0.1, 0.2, 0.3}},
                        {"high", {0.9, 0.8, 0.7}}}},
                      {"roughness", {{"type", "perlin"}, {"low", 0.25}, {"high", 0.75}, {"texCoord", 1}}}}}});
    const scene::Scene scene = writer.load(testFolder() / "procedural-texture.gltf");
    const scene::Material& m = scene.materials[0];
    ASSERT_TRUE(m.proceduralBaseColor && m.proceduralRoughness);
    EXPECT_EQ(m.proceduralBaseColor->resolution, 128);
    EXPECT_EQ(m.proceduralBaseColor->noise.octaves, 2);
    EXPECT_EQ(m.proceduralBaseColor->low, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
    EXPECT_EQ(m.proceduralBaseColor->high, glm::vec4(0.9f, 0.8f, 0.7f, 1.0f));
    EXPECT_EQ(m.proceduralRoughness->resolution, 256);
    EXPECT_EQ(m.proceduralRoughness->texCoord, 1);
    EXPECT_FLOAT_EQ(m.proceduralRoughness->low.x, 0.25f);
    EXPECT_FLOAT_EQ(m.proceduralRoughness->high.x, 0.75f);
}

TEST(ProceduralTextureExtension, InvalidValuesAreLoadErrors) {
    const std::vector<std::pair<Json, std::string>> cases = {
        {Json::object(), "needs 'baseColor' or 'roughness'"},
        {{{"roughness", {{"type", "perlin"}, {"low", 2}}}}, "value must be in [0, 1]"},
        {{{"baseColor", {{"type", "perlin"}, {"resolution", 5000}}}}, "resolution must be 1..4096"},
        {{{"baseColor", {{"type", "perlin"}, {"high", {1, 1}}}}}, "'high' is not an array of 3 numbers"},
    };
    for (const auto& [extension, expected] : cases) {
        GltfWriter writer = writerWith({{"NACRE_texture_procedural", extension}});
        const std::string error = loadErrorOf(writer.write(testFolder() / "bad.gltf"));
        EXPECT_NE(error.find(expected), std::string::npos) << extension.dump() << "\n  gave: " << error;
    }
}

TEST(ProceduralTextureExtension, BothExtensionsAreSupportedWhenRequired) {
    GltfWriter writer = writerWith({{"NACRE_texture_procedural", {{"roughness", {{"type", "perlin"}}}}}});
    writer.document["extensionsRequired"] = {"NACRE_materials_displacement", "NACRE_texture_procedural"};
    EXPECT_EQ(loadErrorOf(writer.write(testFolder() / "required.gltf")), "");
}

} // namespace
} // namespace nacre::test
