// Invalid input: every failure is a LoadError reading "<file>: <what> (<where>)", never a crash.
#include "GltfWriter.h"

#include <gtest/gtest.h>
#include <initializer_list>

namespace nacre::test {
namespace {

// Loads the file and checks that the message names the file and each of `fragments`.
void expectLoadError(const std::filesystem::path& file, std::initializer_list<std::string> fragments) {
    const std::string message = loadErrorOf(file);
    ASSERT_FALSE(message.empty()) << file << " loaded";
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    for (const auto& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
}

void expectLoadError(GltfWriter& writer, const std::string& name,
                     std::initializer_list<std::string> fragments,
                     BufferStorage storage = BufferStorage::DataUri) {
    expectLoadError(writer.write(testFolder() / name, storage), fragments);
}

TEST(Validation, MissingFile) {
    expectLoadError(testFolder() / "absent.gltf", {"file not found"});
}

TEST(Validation, MalformedJson) {
    const auto file = testFolder() / "broken.gltf";
    writeFile(file, std::string(R"({"asset": {"version": "2.0"}, "nodes": [)"));
    expectLoadError(file, {"malformed JSON", "byte"});
}

TEST(Validation, WrongVersion) {
    GltfWriter writer;
    writer.document["asset"]["version"] = "1.0";
    expectLoadError(writer, "v1.gltf", {"version 1.0", "asset.version"});
}

TEST(Validation, GlbWithBadMagic) {
    auto glb = makeGlb(GltfWriter().document.dump(), {});
    glb[0] = 'X';
    const auto file = testFolder() / "magic.glb";
    writeFile(file, glb);
    expectLoadError(file, {"bad magic", "GLB header"});
}

TEST(Validation, GlbWithTruncatedChunk) {
    auto bytes = makeGlb(GltfWriter().document.dump(), std::vector<std::uint8_t>(16, 0));
    // The BIN chunk header sits 24 bytes from the end: make it claim 200 bytes where 16 remain.
    bytes[bytes.size() - 24] = 200;
    const auto file = testFolder() / "truncated.glb";
    writeFile(file, bytes);
    expectLoadError(file, {"GLB chunk truncated", "GLB chunk 1"});
}

TEST(Validation, GlbShorterThanItsHeaderSays) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    const auto file = writer.write(testFolder() / "cut.glb", BufferStorage::Glb);
    auto bytes = makeGlb(writer.document.dump(), writer.bin);
    bytes.resize(bytes.size() - 8);
    writeFile(file, bytes);
    expectLoadError(file, {"GLB truncated", "GLB header"});
}

TEST(Validation, AccessorPastTheEndOfItsBufferView) {
    GltfWriter writer;
    const int view = writer.addView(std::vector<float>(9, 0.0f));
    writer.addMeshNode(
        {{"attributes", {{"POSITION", writer.addAccessor(view, 5126, 3, "VEC3", {{"byteOffset", 4}})}}}});
    expectLoadError(writer, "accessor.gltf",
                    {"accessors[0]", "meshes[0].primitives[0].attributes.POSITION", "needs bytes"});
}

TEST(Validation, StrideMakesTheAccessorOverrun) {
    GltfWriter writer;
    const int view =
        writer.addView(std::vector<float>(12, 0.0f), 16);    // 3 vec3 at stride 16 need 44 of 48: ok
    writer.document["bufferViews"][view]["byteLength"] = 40; // now they do not fit
    writer.addMeshNode({{"attributes", {{"POSITION", writer.addAccessor(view, 5126, 3, "VEC3")}}}});
    expectLoadError(writer, "stride.gltf", {"accessors[0]", "needs bytes [0, 44)"});
}

TEST(Validation, BufferViewOutsideItsBuffer) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    writer.document["bufferViews"][0]["byteLength"] = 1000;
    expectLoadError(writer, "view.gltf", {"bufferViews[0]", "outside buffers[0]"});
}

TEST(Validation, IndexValueAtOrPastTheVertexCount) {
    GltfWriter writer;
    Json primitive = trianglePrimitive(writer);
    primitive["indices"] = writer.addIndices({0, 1, 3});
    writer.addMeshNode(primitive);
    expectLoadError(writer, "index.gltf",
                    {"index value 3", ">= the vertex count 3", "meshes[0].primitives[0].indices"});
}

TEST(Validation, AttributeCountsDiffer) {
    GltfWriter writer;
    Json primitive = trianglePrimitive(writer);
    primitive["attributes"]["NORMAL"] = writer.addFloats({0, 0, 1, 0, 0, 1}, "VEC3");
    writer.addMeshNode(primitive);
    expectLoadError(writer, "counts.gltf", {"NORMAL has 2 elements", "attributes.NORMAL"});
}

TEST(Validation, MissingPosition) {
    GltfWriter writer;
    writer.addMeshNode({{"attributes", {{"NORMAL", writer.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3")}}}});
    expectLoadError(writer, "noposition.gltf", {"no POSITION", "meshes[0].primitives[0].attributes"});
}

TEST(Validation, NormalizedFloatIsRejected) {
    GltfWriter writer;
    Json primitive = trianglePrimitive(writer);
    primitive["attributes"]["TEXCOORD_0"] = writer.addAccessor(writer.addView(std::vector<float>(6, 0.0f)),
                                                               5126, 3, "VEC2", {{"normalized", true}});
    writer.addMeshNode(primitive);
    expectLoadError(writer, "normalized.gltf", {"normalized", "accessors[1]"});
}

TEST(Validation, SparseIndexPastTheCount) {
    GltfWriter writer;
    const int indices = writer.addView(std::vector<std::uint8_t>{7});
    const int values = writer.addView(std::vector<float>{1, 1, 1});
    writer.addMeshNode(
        {{"attributes",
          {{"POSITION", writer.addAccessor(-1, 5126, 3, "VEC3",
                                           {{"sparse",
                                             {{"count", 1},
                                              {"indices", {{"bufferView", indices}, {"componentType", 5121}}},
                                              {"values", {{"bufferView", values}}}}}})}}}});
    expectLoadError(writer, "sparse.gltf", {"sparse index 7", "sparse.indices"});
}

TEST(Validation, ComponentTypeIntIsNotGltf) {
    GltfWriter writer;
    Json primitive = trianglePrimitive(writer);
    primitive["attributes"]["TEXCOORD_0"] =
        writer.addAccessor(writer.addView(std::vector<std::int32_t>(6, 0)), 5124, 3, "VEC2");
    writer.addMeshNode(primitive);
    expectLoadError(writer, "int.gltf", {"componentType 5124", "accessors[1]"});
}

TEST(Validation, IndexOutOfRangeForEveryKindOfReference) {
    struct Case {
        const char* name;
        void (*edit)(GltfWriter&);
        std::initializer_list<std::string> fragments;
    };
    const Case cases[] = {
        {"texture",
         [](GltfWriter& w) {
             w.push("materials", {{"normalTexture", {{"index", 4}}}});
         },
         {"texture index 4", "materials[0].normalTexture.index"}},
        {"image",
         [](GltfWriter& w) {
             w.push("textures", {{"source", 2}});
         },
         {"image index 2", "textures[0].source"}},
        {"sampler",
         [](GltfWriter& w) {
             w.push("textures", {{"sampler", 1}});
         },
         {"sampler index 1", "textures[0].sampler"}},
        {"material",
         [](GltfWriter& w) { w.document["meshes"][0]["primitives"][0]["material"] = 3; },
         {"material index 3", "meshes[0].primitives[0].material"}},
        {"mesh",
         [](GltfWriter& w) { w.document["nodes"][0]["mesh"] = 5; },
         {"mesh index 5", "nodes[0].mesh"}},
        {"node",
         [](GltfWriter& w) { w.document["nodes"][0]["children"] = {9}; },
         {"node index 9", "nodes[0].children[0]"}},
        {"scene-node",
         [](GltfWriter& w) {
             w.document["scenes"][0]["nodes"] = {0, 6};
         },
         {"node index 6", "scenes[0].nodes[1]"}},
        {"camera",
         [](GltfWriter& w) { w.document["nodes"][0]["camera"] = 0; },
         {"camera index 0", "nodes[0].camera"}},
        {"light",
         [](GltfWriter& w) {
             w.document["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 2}}}};
         },
         {"light index 2", "nodes[0].extensions.KHR_lights_punctual.light"}},
        {"scene", [](GltfWriter& w) { w.document["scene"] = 4; }, {"scene index 4", "(scene)"}},
        {"indices",
         [](GltfWriter& w) { w.document["meshes"][0]["primitives"][0]["indices"] = 8; },
         {"accessor index 8", "meshes[0].primitives[0].indices"}},
        {"attribute",
         [](GltfWriter& w) { w.document["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 8; },
         {"accessor index 8", "attributes.NORMAL"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        GltfWriter writer;
        writer.addMeshNode(trianglePrimitive(writer));
        c.edit(writer);
        expectLoadError(writer, std::string(c.name) + ".gltf", c.fragments);
    }
}

TEST(Validation, NodeCycle) {
    GltfWriter writer;
    writer.document["nodes"] = {{{"children", {1}}}, {{"children", {2}}}, {{"children", {0}}}};
    writer.document["scenes"] = {{{"nodes", {0}}}};
    expectLoadError(writer, "cycle.gltf", {"node"});
    const std::string message = loadErrorOf(testFolder() / "cycle.gltf");
    EXPECT_TRUE(message.find("cycle") != std::string::npos ||
                message.find("two parents") != std::string::npos)
        << message;
}

TEST(Validation, NodeThatIsItsOwnChild) {
    GltfWriter writer;
    writer.document["nodes"] = {{{"children", {0}}}};
    expectLoadError(writer, "self.gltf", {"node cycle", "nodes[0]"});
}

TEST(Validation, NodeWithTwoParents) {
    GltfWriter writer;
    writer.document["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, Json::object()};
    expectLoadError(writer, "parents.gltf", {"node 2 has two parents", "nodes[1].children"});
}

TEST(Validation, RequiredUnsupportedExtensionIsNamed) {
    GltfWriter writer;
    writer.document["extensionsUsed"] = {"EXT_nacre_unknown"};
    writer.document["extensionsRequired"] = {"EXT_nacre_unknown"};
    expectLoadError(writer, "unknown.gltf",
                    {"required extension EXT_nacre_unknown", "extensionsRequired[0]"});
}

TEST(Validation, OptionalUnsupportedExtensionIsAWarning) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    writer.document["extensionsUsed"] = {"EXT_lights_ies", "KHR_texture_transform"};
    const auto scene = writer.load(testFolder() / "ies.gltf");
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("EXT_lights_ies"), std::string::npos);
    EXPECT_EQ(scene.meshes.size(), 1u);
}

TEST(Validation, RequiredSupportedExtensionLoads) {
    GltfWriter writer;
    writer.document["extensionsUsed"] = {"KHR_texture_transform"};
    writer.document["extensionsRequired"] = {"KHR_texture_transform"};
    EXPECT_TRUE(loadErrorOf(writer.write(testFolder() / "ok.gltf")).empty());
}

// ---- URI confinement ------------------------------------------------------------------------------

// A model in <folder>/model/ whose buffer uri is `uri`, with a real file outside the folder to steal.
void expectRefusedBufferUri(const std::string& uri, const std::string& reason) {
    const auto folder = testFolder();
    std::filesystem::create_directories(folder / "model");
    writeFile(folder / "secret.bin", std::vector<std::uint8_t>(36, 7));
    GltfWriter writer;
    writer.document["buffers"] = {{{"byteLength", 36}, {"uri", uri}}};
    const auto file = folder / "model" / "escape.gltf";
    writeFile(file, writer.document.dump());
    expectLoadError(file, {"uri '" + uri + "' is refused", reason, "buffers[0].uri"});
}

TEST(UriConfinement, DotDotEscapeIsRefused) {
    expectRefusedBufferUri("../secret.bin", "escapes the model's folder");
}

TEST(UriConfinement, PercentEncodedDotDotIsRefused) {
    expectRefusedBufferUri("%2e%2e/secret.bin", "escapes the model's folder");
    expectRefusedBufferUri("sub/%2E%2E/%2e%2e/secret.bin", "escapes the model's folder");
}

TEST(UriConfinement, AbsolutePathIsRefused) {
    const auto secret = std::filesystem::path(NACRE_TEST_OUTPUT_DIR) / "scene" /
                        "UriConfinement.AbsolutePathIsRefused" / "secret.bin"; // written by the helper
    expectRefusedBufferUri(secret.string(), "absolute path");
}

TEST(UriConfinement, FileSchemeIsRefused) {
    expectRefusedBufferUri("file:///etc/passwd", "scheme");
}

TEST(UriConfinement, ImageUriEscapeIsRefused) {
    const auto folder = testFolder();
    std::filesystem::create_directories(folder / "model");
    writeFile(folder / "stolen.png", tinyPng());
    GltfWriter writer;
    writer.push("images", {{"uri", "..%2Fstolen.png"}});
    const auto file = folder / "model" / "image.gltf";
    writeFile(file, writer.document.dump());
    expectLoadError(file, {"is refused", "images[0].uri"});
}

TEST(UriConfinement, InsideTheFolderIsFineEvenThroughDotDot) {
    const auto folder = testFolder();
    std::filesystem::create_directories(folder / "sub");
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    writer.write(folder / "data.gltf", BufferStorage::ExternalBin); // writes data.bin
    Json document = writer.document;
    document["buffers"] = {{{"byteLength", writer.bin.size()}, {"uri", "sub/../data.bin"}}};
    writeFile(folder / "dotdot.gltf", document.dump());
    EXPECT_EQ(loadErrorOf(folder / "dotdot.gltf"), "");
}

TEST(UriConfinement, MissingExternalBufferIsAClearError) {
    GltfWriter writer;
    writer.document["buffers"] = {{{"byteLength", 12}, {"uri", "nowhere.bin"}}};
    expectLoadError(writer, "missing.gltf", {"nowhere.bin"});
}

TEST(UriConfinement, MissingExternalImageIsAClearError) {
    GltfWriter writer;
    writer.push("images", {{"uri", "nowhere.png"}});
    expectLoadError(writer, "missingimage.gltf", {"image file not found", "nowhere.png", "images[0]"});
}

} // namespace
} // namespace nacre::test
