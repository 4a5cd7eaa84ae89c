// Materials (glTF 2.0 §3.9), textures, samplers and images (§3.8), and the KHR material extensions.
#include "GltfWriter.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

using nacre::scene::AlphaMode;

std::string pngDataUri() {
    return "data:image/png;base64," + base64(tinyPng());
}

// A document with one PNG image, one texture and the given materials.
GltfWriter texturedWriter(Json materials) {
    GltfWriter writer;
    writer.push("images", {{"uri", pngDataUri()}});
    writer.push("textures", {{"source", 0}});
    writer.document["materials"] = std::move(materials);
    return writer;
}

TEST(TextureTransform, MatrixMatchesTheExtensionsReferenceShader) {
    // The extension's README example: offset [0, 1], rotation pi/2, scale [0.5, 0.5].
    nacre::scene::TextureTransform transform;
    transform.offset = {0.0f, 1.0f};
    transform.rotation = 1.57079632679f;
    transform.scale = {0.5f, 0.5f};
    const glm::mat3 m = transform.matrix();
    // GLSL: translation * rotation * scale with rotation = mat3(c, s, 0, -s, c, 0, 0, 0, 1).
    const glm::vec3 a = m * glm::vec3(1, 0, 1);
    EXPECT_NEAR(a.x, 0.0f, 1e-6f);
    EXPECT_NEAR(a.y, 1.5f, 1e-6f);
    const glm::vec3 b = m * glm::vec3(0, 1, 1);
    EXPECT_NEAR(b.x, -0.5f, 1e-6f);
    EXPECT_NEAR(b.y, 1.0f, 1e-6f);
    EXPECT_NEAR(m[2][0], 0.0f, 1e-6f); // the offset is the third column
    EXPECT_NEAR(m[2][1], 1.0f, 1e-6f);
}

TEST(TextureTransform, IdentityByDefault) {
    EXPECT_EQ(nacre::scene::TextureTransform{}.matrix(), glm::mat3(1.0f));
}

TEST(Material, PbrFactorsTexturesAndTheirTexCoordSets) {
    GltfWriter writer = texturedWriter(Json::array({{
        {"name", "full"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {0.5, 0.25, 1, 0.75}},
          {"baseColorTexture", {{"index", 0}, {"texCoord", 1}}},
          {"metallicFactor", 0.3},
          {"roughnessFactor", 0.6},
          {"metallicRoughnessTexture", {{"index", 0}}}}},
        {"normalTexture", {{"index", 0}, {"scale", 0.8}, {"texCoord", 1}}},
        {"occlusionTexture", {{"index", 0}, {"strength", 0.4}}},
        {"emissiveTexture", {{"index", 0}}},
        {"emissiveFactor", {1, 0.5, 0}},
        {"alphaMode", "MASK"},
        {"alphaCutoff", 0.3},
        {"doubleSided", true},
    }}));
    const auto scene = writer.load(testFolder() / "material.gltf");
    ASSERT_EQ(scene.materials.size(), 1u);
    const auto& m = scene.materials[0];
    EXPECT_EQ(m.name, "full");
    EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1, 0.75f));
    EXPECT_EQ(m.baseColorTexture.texture, 0);
    EXPECT_EQ(m.baseColorTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(m.metallicFactor, 0.3f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 0.6f);
    EXPECT_TRUE(m.metallicRoughnessTexture.present());
    EXPECT_FLOAT_EQ(m.normalScale, 0.8f);
    EXPECT_EQ(m.normalTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(m.occlusionStrength, 0.4f);
    EXPECT_TRUE(m.emissiveTexture.present());
    EXPECT_EQ(m.emissiveFactor, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.3f);
    EXPECT_TRUE(m.doubleSided);
    EXPECT_FALSE(m.usesSpecularExtension);
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(Material, DefaultsFollowTheSpec) {
    GltfWriter writer;
    writer.push("materials", Json::object());
    const auto m = writer.load(testFolder() / "defaults.gltf").materials.at(0);
    EXPECT_EQ(m.baseColorFactor, glm::vec4(1.0f));
    EXPECT_FLOAT_EQ(m.metallicFactor, 1.0f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 1.0f);
    EXPECT_EQ(m.alphaMode, AlphaMode::Opaque);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.5f);
    EXPECT_FALSE(m.baseColorTexture.present());
    EXPECT_FLOAT_EQ(m.ior, 1.5f);
}

TEST(Material, BlendIsWarnedOncePerMaterial) {
    GltfWriter writer;
    writer.document["materials"] = {{{"name", "glass"}, {"alphaMode", "BLEND"}}, {{"alphaMode", "BLEND"}}};
    const auto scene = writer.load(testFolder() / "blend.gltf");
    EXPECT_EQ(scene.materials[0].alphaMode, AlphaMode::Blend);
    ASSERT_EQ(scene.warnings.size(), 2u);
    EXPECT_NE(scene.warnings[0].find("BLEND is not supported yet: drawn opaque"), std::string::npos);
    EXPECT_NE(scene.warnings[0].find("materials[0] \"glass\""), std::string::npos) << scene.warnings[0];
    EXPECT_NE(scene.warnings[1].find("materials[1]"), std::string::npos);
}

TEST(Material, TextureTransformOnEveryReferenceWithItsTexCoordOverride) {
    const Json transform = {{"KHR_texture_transform",
                             {{"offset", {0.5, 0}}, {"rotation", 0.1}, {"scale", {2, 3}}, {"texCoord", 1}}}};
    GltfWriter writer = texturedWriter(Json::array({{
        {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"extensions", transform}}}}},
        {"normalTexture", {{"index", 0}, {"extensions", transform}}},
        {"extensions",
         {{"KHR_materials_specular", {{"specularTexture", {{"index", 0}, {"extensions", transform}}}}}}},
    }}));
    writer.document["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_specular"};
    const auto m = writer.load(testFolder() / "transform.gltf").materials.at(0);
    for (const auto* ref : {&m.baseColorTexture, &m.normalTexture, &m.specularTexture}) {
        ASSERT_TRUE(ref->transform.has_value());
        EXPECT_EQ(ref->transform->offset, glm::vec2(0.5f, 0));
        EXPECT_FLOAT_EQ(ref->transform->rotation, 0.1f);
        EXPECT_EQ(ref->transform->scale, glm::vec2(2, 3));
        EXPECT_EQ(ref->texCoord, 0);
        EXPECT_EQ(ref->effectiveTexCoord(), 1);
    }
    EXPECT_FALSE(m.emissiveTexture.transform.has_value());
}

TEST(Material, EmissiveStrengthIorAndSpecularExtensions) {
    GltfWriter writer = texturedWriter(Json::array({{
        {"emissiveFactor", {1, 1, 1}},
        {"extensions",
         {{"KHR_materials_emissive_strength", {{"emissiveStrength", 5}}},
          {"KHR_materials_ior", {{"ior", 1.33}}},
          {"KHR_materials_specular",
           {{"specularFactor", 0.7},
            {"specularColorFactor", {0.9, 0.8, 0.7}},
            {"specularTexture", {{"index", 0}}},
            {"specularColorTexture", {{"index", 0}, {"texCoord", 1}}}}}}},
    }}));
    const auto m = writer.load(testFolder() / "extensions.gltf").materials.at(0);
    EXPECT_FLOAT_EQ(m.emissiveStrength, 5.0f);
    EXPECT_EQ(m.emission(), glm::vec3(5.0f));
    EXPECT_FLOAT_EQ(m.ior, 1.33f);
    EXPECT_FLOAT_EQ(m.specularFactor, 0.7f);
    EXPECT_EQ(m.specularColorFactor, glm::vec3(0.9f, 0.8f, 0.7f));
    EXPECT_TRUE(m.specularTexture.present());
    EXPECT_EQ(m.specularColorTexture.texCoord, 1);
    EXPECT_TRUE(m.usesSpecularExtension);
}

TEST(Material, UnlitExtension) {
    GltfWriter writer = texturedWriter(Json::array({
        {{"extensions", {{"KHR_materials_unlit", Json::object()}}}},
        Json::object(),
    }));
    writer.document["extensionsRequired"] = {"KHR_materials_unlit"};
    writer.document["extensionsUsed"] = {"KHR_materials_unlit"};
    const auto scene = writer.load(testFolder() / "unlit.gltf");
    EXPECT_TRUE(scene.materials.at(0).unlit);
    EXPECT_FALSE(scene.materials.at(1).unlit);
}

TEST(Material, ClearcoatExtension) {
    GltfWriter writer = texturedWriter(Json::array({
        {{"extensions",
          {{"KHR_materials_clearcoat",
            {{"clearcoatFactor", 0.8},
             {"clearcoatTexture", {{"index", 0}}},
             {"clearcoatRoughnessFactor", 0.25},
             {"clearcoatRoughnessTexture", {{"index", 0}, {"texCoord", 1}}},
             {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}}}}}},
        Json::object(),
    }));
    const auto scene = writer.load(testFolder() / "clearcoat.gltf");
    const auto& m = scene.materials.at(0);
    EXPECT_FLOAT_EQ(m.clearcoatFactor, 0.8f);
    EXPECT_FLOAT_EQ(m.clearcoatRoughnessFactor, 0.25f);
    EXPECT_TRUE(m.clearcoatTexture.present());
    EXPECT_EQ(m.clearcoatRoughnessTexture.texCoord, 1);
    EXPECT_TRUE(m.clearcoatNormalTexture.present());
    EXPECT_FLOAT_EQ(m.clearcoatNormalScale, 0.5f);
    EXPECT_TRUE(m.hasClearcoat());
    EXPECT_FALSE(scene.materials.at(1).hasClearcoat()); // the extension's default factor is 0

    GltfWriter bad = texturedWriter(
        Json::array({{{"extensions", {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.5}}}}}}}));
    try {
        (void)bad.load(testFolder() / "bad-clearcoat.gltf");
        FAIL() << "loaded";
    } catch (const nacre::scene::LoadError& error) {
        EXPECT_NE(std::string(error.what()).find("clearcoatFactor must be in [0, 1]"), std::string::npos)
            << error.what();
    }
}

TEST(Material, SheenExtension) {
    GltfWriter writer = texturedWriter(Json::array({
        {{"extensions",
          {{"KHR_materials_sheen",
            {{"sheenColorFactor", {0.9, 0.5, 0.1}},
             {"sheenColorTexture", {{"index", 0}}},
             {"sheenRoughnessFactor", 0.4},
             {"sheenRoughnessTexture", {{"index", 0}, {"texCoord", 1}}}}}}}},
        {{"extensions", {{"KHR_materials_sheen", Json::object()}}}},
        Json::object(),
    }));
    const auto scene = writer.load(testFolder() / "sheen.gltf");
    const auto& m = scene.materials.at(0);
    EXPECT_EQ(m.sheenColorFactor, glm::vec3(0.9f, 0.5f, 0.1f));
    EXPECT_FLOAT_EQ(m.sheenRoughnessFactor, 0.4f);
    EXPECT_TRUE(m.sheenColorTexture.present());
    EXPECT_EQ(m.sheenRoughnessTexture.texCoord, 1);
    EXPECT_TRUE(m.hasSheen());
    EXPECT_FALSE(scene.materials.at(1).hasSheen()); // the extension's default color is black: no sheen
    EXPECT_FALSE(scene.materials.at(2).hasSheen());

    const std::pair<Json, const char*> bad[] = {
        {{{"sheenColorFactor", {0.5, 1.5, 0.5}}}, "sheenColorFactor components must be in [0, 1]"},
        {{{"sheenRoughnessFactor", -0.1}}, "sheenRoughnessFactor must be in [0, 1]"},
    };
    for (const auto& [extension, message] : bad) {
        GltfWriter badWriter =
            texturedWriter(Json::array({{{"extensions", {{"KHR_materials_sheen", extension}}}}}));
        try {
            (void)badWriter.load(testFolder() / "bad-sheen.gltf");
            ADD_FAILURE() << "loaded " << extension.dump();
        } catch (const nacre::scene::LoadError& error) {
            EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
            EXPECT_NE(std::string(error.what()).find("KHR_materials_sheen"), std::string::npos)
                << error.what();
        }
    }
}

TEST(Material, AnisotropyExtension) {
    GltfWriter writer = texturedWriter(Json::array({
        {{"extensions",
          {{"KHR_materials_anisotropy",
            {{"anisotropyStrength", 0.6},
             {"anisotropyRotation", 1.25},
             {"anisotropyTexture", {{"index", 0}}}}}}}},
        {{"extensions", {{"KHR_materials_anisotropy", Json::object()}}}},
    }));
    const auto scene = writer.load(testFolder() / "anisotropy.gltf");
    const auto& m = scene.materials.at(0);
    EXPECT_FLOAT_EQ(m.anisotropyStrength, 0.6f);
    EXPECT_FLOAT_EQ(m.anisotropyRotation, 1.25f);
    EXPECT_TRUE(m.anisotropyTexture.present());
    EXPECT_TRUE(m.hasAnisotropy());
    EXPECT_FALSE(scene.materials.at(1).hasAnisotropy()); // the extension's default strength is 0

    GltfWriter bad = texturedWriter(
        Json::array({{{"extensions", {{"KHR_materials_anisotropy", {{"anisotropyStrength", 2.0}}}}}}}));
    try {
        (void)bad.load(testFolder() / "bad-anisotropy.gltf");
        FAIL() << "loaded";
    } catch (const nacre::scene::LoadError& error) {
        EXPECT_NE(std::string(error.what()).find("anisotropyStrength must be in [0, 1]"), std::string::npos)
            << error.what();
    }
}

TEST(Material, IridescenceExtension) {
    GltfWriter writer = texturedWriter(Json::array({
        {{"extensions",
          {{"KHR_materials_iridescence",
            {{"iridescenceFactor", 0.7},
             {"iridescenceTexture", {{"index", 0}}},
             {"iridescenceIor", 1.8},
             {"iridescenceThicknessMinimum", 200},
             {"iridescenceThicknessMaximum", 600},
             {"iridescenceThicknessTexture", {{"index", 0}, {"texCoord", 1}}}}}}}},
        {{"extensions", {{"KHR_materials_iridescence", Json::object()}}}},
    }));
    const auto scene = writer.load(testFolder() / "iridescence.gltf");
    const auto& m = scene.materials.at(0);
    EXPECT_FLOAT_EQ(m.iridescenceFactor, 0.7f);
    EXPECT_FLOAT_EQ(m.iridescenceIor, 1.8f);
    EXPECT_FLOAT_EQ(m.iridescenceThicknessMinimum, 200.0f);
    EXPECT_FLOAT_EQ(m.iridescenceThicknessMaximum, 600.0f);
    EXPECT_TRUE(m.iridescenceTexture.present());
    EXPECT_EQ(m.iridescenceThicknessTexture.texCoord, 1);
    EXPECT_TRUE(m.hasIridescence());
    const auto& defaults = scene.materials.at(1); // the extension's defaults: factor 0, 1.3, 100-400 nm
    EXPECT_FALSE(defaults.hasIridescence());
    EXPECT_FLOAT_EQ(defaults.iridescenceIor, 1.3f);
    EXPECT_FLOAT_EQ(defaults.iridescenceThicknessMinimum, 100.0f);
    EXPECT_FLOAT_EQ(defaults.iridescenceThicknessMaximum, 400.0f);

    const std::pair<Json, const char*> bad[] = {
        {{{"iridescenceFactor", 1.5}}, "iridescenceFactor must be in [0, 1]"},
        {{{"iridescenceIor", 0.5}}, "iridescenceIor must be >= 1"},
        {{{"iridescenceThicknessMaximum", -1}}, "iridescenceThicknessMaximum must be >= 0"},
    };
    for (const auto& [extension, message] : bad) {
        GltfWriter badWriter =
            texturedWriter(Json::array({{{"extensions", {{"KHR_materials_iridescence", extension}}}}}));
        try {
            (void)badWriter.load(testFolder() / "bad-iridescence.gltf");
            ADD_FAILURE() << "loaded " << extension.dump();
        } catch (const nacre::scene::LoadError& error) {
            EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
        }
    }
}

TEST(Sampler, GlEnumsAndDefaultsForUndefinedFilters) {
    GltfWriter writer;
    writer.push("images", {{"uri", pngDataUri()}});
    writer.push("samplers", {{"magFilter", 9728}, {"minFilter", 9984}, {"wrapS", 33071}, {"wrapT", 33648}});
    writer.push("samplers", Json::object());
    writer.push("textures", {{"source", 0}, {"sampler", 0}});
    writer.push("textures", {{"source", 0}, {"sampler", 1}});
    writer.push("textures", {{"source", 0}});
    const auto scene = writer.load(testFolder() / "samplers.gltf");
    EXPECT_EQ(scene.samplers[0].magFilter, 9728);
    EXPECT_EQ(scene.samplers[0].minFilter, 9984);
    EXPECT_EQ(scene.samplers[0].wrapS, 33071);
    EXPECT_EQ(scene.samplers[0].wrapT, 33648);
    EXPECT_EQ(scene.samplers[1].magFilter, nacre::scene::Sampler{}.magFilter);
    EXPECT_EQ(scene.samplers[1].minFilter, nacre::scene::Sampler{}.minFilter);
    EXPECT_EQ(scene.samplers[1].wrapS, 10497);
    EXPECT_EQ(scene.textures[2].sampler, -1);
}

TEST(Image, PngDecodesToStraightAlphaRgba) {
    GltfWriter writer;
    writer.push("images", {{"uri", pngDataUri()}});
    const auto image = writer.load(testFolder() / "png.gltf").images.at(0);
    EXPECT_EQ(image.width, 2);
    EXPECT_EQ(image.height, 1);
    // Not premultiplied: the half-transparent green stays full green.
    EXPECT_EQ(image.rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 128}));
}

TEST(Image, FromAnExternalFileAndFromAGlbBufferView) {
    const auto folder = testFolder();
    writeFile(folder / "tex ture.png", tinyPng());
    GltfWriter external;
    external.push("images", {{"uri", "tex%20ture.png"}}); // percent-encoded space (§2.8)
    EXPECT_EQ(external.load(folder / "external.gltf").images.at(0).name, "tex%20ture.png");

    GltfWriter glb;
    const int view = glb.addView(tinyPng().data(), tinyPng().size());
    glb.push("images", {{"bufferView", view}, {"mimeType", "image/png"}, {"name", "embedded"}});
    const auto image = glb.load(folder / "embedded.glb", BufferStorage::Glb).images.at(0);
    EXPECT_EQ(image.name, "embedded");
    EXPECT_EQ(image.rgba[6], 0);
}

TEST(Image, UndecodableImageNamesTheImageAndItsIndex) {
    GltfWriter writer;
    writer.push("images", {{"uri", pngDataUri()}});
    writer.push("images", {{"uri", "data:image/png;base64," + base64({1, 2, 3, 4, 5, 6, 7, 8, 9})},
                           {"name", "broken"}});
    const std::string message = loadErrorOf(writer.write(testFolder() / "badimage.gltf"));
    EXPECT_NE(message.find("badimage.gltf"), std::string::npos) << message;
    EXPECT_NE(message.find("\"broken\""), std::string::npos) << message;
    EXPECT_NE(message.find("images[1]"), std::string::npos) << message;
}

TEST(Image, TruncatedPngIsAnErrorNotACrash) {
    auto png = tinyPng();
    png.resize(40);
    GltfWriter writer;
    writer.push("images", {{"uri", "data:image/png;base64," + base64(png)}});
    const std::string message = loadErrorOf(writer.write(testFolder() / "truncated.gltf"));
    EXPECT_NE(message.find("images[0]"), std::string::npos) << message;
}

} // namespace
} // namespace nacre::test

namespace nacre::test {
namespace {

// KHR_texture_basisu (docs/scene.md): Debian 12 has no KTX2 library, so a KTX2 image is only
// acceptable where the texture also names a PNG or JPEG source to fall back to.
std::vector<std::uint8_t> ktx2Bytes() {
    std::vector<std::uint8_t> bytes = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
    bytes.resize(64, 0);
    return bytes;
}

// One material whose base color texture has a PNG source (image 0) unless `withFallback` is false,
// and a KHR_texture_basisu source (image 1, KTX2 bytes in a buffer view).
GltfWriter basisuScene(bool withFallback, bool required) {
    GltfWriter writer;
    writer.addMeshNode({{"attributes",
                         {{"POSITION", writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")},
                          {"TEXCOORD_0", writer.addFloats({0, 0, 1, 0, 0, 1}, "VEC2")}}},
                        {"material", 0}});
    writer.push("images", {{"uri", "data:image/png;base64," + base64(tinyPng())}});
    writer.push("images", {{"bufferView", writer.addView(ktx2Bytes())}, {"mimeType", "image/ktx2"}});
    Json texture = {{"extensions", {{"KHR_texture_basisu", {{"source", 1}}}}}};
    if (withFallback) texture["source"] = 0;
    writer.push("textures", texture);
    writer.push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
    writer.document["extensionsUsed"] = {"KHR_texture_basisu"};
    if (required) writer.document["extensionsRequired"] = {"KHR_texture_basisu"};
    return writer;
}

TEST(TextureBasisu, OptionalFallsBackToThePngSource) {
    GltfWriter writer = basisuScene(true, false);
    const auto scene = writer.load(testFolder() / "fallback.gltf");
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].image, 0);
    ASSERT_EQ(scene.images.size(), 2u);
    EXPECT_EQ(scene.images[0].width, 2);
    EXPECT_EQ(scene.images[1].width, 0) << "the KTX2 image is left undecoded";
    EXPECT_TRUE(scene.images[1].rgba.empty());
}

TEST(TextureBasisu, RequiredIsRefusedNamingTheExtension) {
    GltfWriter writer = basisuScene(true, true);
    const std::string message = loadErrorOf(writer.write(testFolder() / "required.gltf"));
    EXPECT_NE(message.find("required extension KHR_texture_basisu is not supported"), std::string::npos)
        << message;
}

TEST(TextureBasisu, AKtx2SourceWithoutFallbackIsRefused) {
    GltfWriter writer = basisuScene(true, false);
    writer.document["textures"][0]["source"] = 1; // the texture's own source is the KTX2 image
    const std::string message = loadErrorOf(writer.write(testFolder() / "ktx2-source.gltf"));
    EXPECT_NE(message.find("KTX2 data (KHR_texture_basisu)"), std::string::npos) << message;
}

} // namespace
} // namespace nacre::test
