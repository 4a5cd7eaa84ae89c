// Accessors (glTF 2.0 §3.6.2): every component type, normalized integers, byteStride, sparse, and the
// primitive topologies the loader converts to triangle lists.
#include "GltfWriter.h"

#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125;

// A triangle whose TEXCOORD_0 accessor holds `values` (6 components) of `componentType`.
template <typename T>
std::vector<glm::vec2> loadTexCoords(const std::vector<T>& values, int componentType, bool normalized) {
    GltfWriter writer;
    Json primitive = trianglePrimitive(writer);
    primitive["attributes"]["TEXCOORD_0"] =
        writer.addAccessor(writer.addView(values), componentType, 3, "VEC2", {{"normalized", normalized}});
    writer.addMeshNode(primitive);
    const auto scene = writer.load(testFolder() / "texcoords.gltf");
    return scene.meshes.at(0).primitives.at(0).texCoords.at(0);
}

TEST(Accessor, SignedByteNormalizedUsesTheSpecFormula) {
    // §3.11: f = max(c / 127, -1): -128 and -127 both give -1.
    const auto uv = loadTexCoords<std::int8_t>({-128, -127, 127, 0, 64, -64}, kByte, true);
    EXPECT_FLOAT_EQ(uv[0].x, -1.0f);
    EXPECT_FLOAT_EQ(uv[0].y, -1.0f);
    EXPECT_FLOAT_EQ(uv[1].x, 1.0f);
    EXPECT_FLOAT_EQ(uv[1].y, 0.0f);
    EXPECT_FLOAT_EQ(uv[2].x, 64.0f / 127.0f);
    EXPECT_FLOAT_EQ(uv[2].y, -64.0f / 127.0f);
}

TEST(Accessor, UnsignedByteNormalized) {
    const auto uv = loadTexCoords<std::uint8_t>({0, 255, 51, 102, 1, 254}, kUnsignedByte, true);
    EXPECT_FLOAT_EQ(uv[0].x, 0.0f);
    EXPECT_FLOAT_EQ(uv[0].y, 1.0f);
    EXPECT_FLOAT_EQ(uv[1].x, 0.2f);
    EXPECT_FLOAT_EQ(uv[2].y, 254.0f / 255.0f);
}

TEST(Accessor, SignedShortNormalized) {
    const auto uv = loadTexCoords<std::int16_t>({-32768, -32767, 32767, 0, 16384, -1}, kShort, true);
    EXPECT_FLOAT_EQ(uv[0].x, -1.0f);
    EXPECT_FLOAT_EQ(uv[0].y, -1.0f);
    EXPECT_FLOAT_EQ(uv[1].x, 1.0f);
    EXPECT_FLOAT_EQ(uv[2].x, 16384.0f / 32767.0f);
    EXPECT_FLOAT_EQ(uv[2].y, -1.0f / 32767.0f);
}

TEST(Accessor, UnsignedShortNormalized) {
    const auto uv = loadTexCoords<std::uint16_t>({0, 65535, 13107, 1, 2, 3}, kUnsignedShort, true);
    EXPECT_FLOAT_EQ(uv[0].y, 1.0f);
    EXPECT_FLOAT_EQ(uv[1].x, 0.2f);
    EXPECT_FLOAT_EQ(uv[2].y, 3.0f / 65535.0f);
}

TEST(Accessor, IntegersWithoutNormalizationKeepTheirValues) {
    EXPECT_FLOAT_EQ(loadTexCoords<std::int8_t>({-5, 7, 0, 0, 0, 0}, kByte, false)[0].x, -5.0f);
    EXPECT_FLOAT_EQ(loadTexCoords<std::uint8_t>({200, 7, 0, 0, 0, 0}, kUnsignedByte, false)[0].x, 200.0f);
    EXPECT_FLOAT_EQ(loadTexCoords<std::int16_t>({-300, 7, 0, 0, 0, 0}, kShort, false)[0].x, -300.0f);
    EXPECT_FLOAT_EQ(loadTexCoords<std::uint16_t>({60000, 7, 0, 0, 0, 0}, kUnsignedShort, false)[0].x,
                    60000.0f);
    EXPECT_FLOAT_EQ(loadTexCoords<std::uint32_t>({70000, 7, 0, 0, 0, 0}, kUnsignedInt, false)[0].x, 70000.0f);
    EXPECT_FLOAT_EQ(loadTexCoords<float>({0.25f, 7, 0, 0, 0, 0}, 5126, false)[0].x, 0.25f);
}

TEST(Accessor, InterleavedAttributesHonourByteStride) {
    // position xyz, normal xyz per vertex: stride 24, two accessors offset 0 and 12 into one view.
    const std::vector<float> interleaved = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0};
    GltfWriter writer;
    const int view = writer.addView(interleaved, 24);
    const int positions = writer.addAccessor(view, 5126, 3, "VEC3");
    const int normals = writer.addAccessor(view, 5126, 3, "VEC3", {{"byteOffset", 12}});
    writer.addMeshNode({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}}});
    const auto primitive = writer.load(testFolder() / "stride.gltf").meshes[0].primitives[0];
    EXPECT_EQ(primitive.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(primitive.positions[2], glm::vec3(0, 1, 0));
    EXPECT_EQ(primitive.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(primitive.normals[1], glm::vec3(0, 1, 0));
    EXPECT_EQ(primitive.normals[2], glm::vec3(1, 0, 0));
}

TEST(Accessor, SparseValuesReplaceTheBaseData) {
    GltfWriter writer;
    const int base = writer.addView(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5});
    const int sparseIndices = writer.addView(std::vector<std::uint8_t>{1, 3});
    const int sparseValues = writer.addView(std::vector<float>{2, 2, 2, 9, 8, 7});
    const int positions =
        writer.addAccessor(base, 5126, 4, "VEC3",
                           {{"sparse",
                             {{"count", 2},
                              {"indices", {{"bufferView", sparseIndices}, {"componentType", kUnsignedByte}}},
                              {"values", {{"bufferView", sparseValues}}}}}});
    writer.addMeshNode(
        {{"attributes", {{"POSITION", positions}}}, {"indices", writer.addIndices({0, 1, 2})}});
    const auto primitive = writer.load(testFolder() / "sparse.gltf").meshes[0].primitives[0];
    EXPECT_EQ(primitive.positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(primitive.positions[1], glm::vec3(2, 2, 2));
    EXPECT_EQ(primitive.positions[2], glm::vec3(0, 1, 0));
    EXPECT_EQ(primitive.positions[3], glm::vec3(9, 8, 7));
    EXPECT_EQ(primitive.boundsMax, glm::vec3(9, 8, 7));
}

TEST(Accessor, SparseWithoutBufferViewStartsFromZeros) {
    GltfWriter writer;
    const int sparseIndices = writer.addView(std::vector<std::uint16_t>{2});
    const int sparseValues = writer.addView(std::vector<float>{0, 3, 0});
    const int positions =
        writer.addAccessor(-1, 5126, 3, "VEC3",
                           {{"sparse",
                             {{"count", 1},
                              {"indices", {{"bufferView", sparseIndices}, {"componentType", kUnsignedShort}}},
                              {"values", {{"bufferView", sparseValues}}}}}});
    writer.addMeshNode({{"attributes", {{"POSITION", positions}}}});
    const auto primitive = writer.load(testFolder() / "sparse-zeros.gltf").meshes[0].primitives[0];
    EXPECT_EQ(primitive.positions[0], glm::vec3(0));
    EXPECT_EQ(primitive.positions[1], glm::vec3(0));
    EXPECT_EQ(primitive.positions[2], glm::vec3(0, 3, 0));
}

TEST(Accessor, NonIndexedTrianglesStayNonIndexed) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    const auto primitive = writer.load(testFolder() / "plain.gltf").meshes[0].primitives[0];
    EXPECT_TRUE(primitive.indices.empty());
    EXPECT_EQ(primitive.triangleCount(), 1u);
    EXPECT_TRUE(primitive.normals.empty()); // geometry/ generates them
}

TEST(Accessor, IndexComponentTypes) {
    for (const int type : {kUnsignedByte, kUnsignedShort, kUnsignedInt}) {
        GltfWriter writer;
        Json primitive = trianglePrimitive(writer);
        int view = -1;
        if (type == kUnsignedByte) view = writer.addView(std::vector<std::uint8_t>{2, 1, 0});
        if (type == kUnsignedShort) view = writer.addView(std::vector<std::uint16_t>{2, 1, 0});
        if (type == kUnsignedInt) view = writer.addView(std::vector<std::uint32_t>{2, 1, 0});
        primitive["indices"] = writer.addAccessor(view, type, 3, "SCALAR");
        writer.addMeshNode(primitive);
        const auto loaded = writer.load(testFolder() / "indices.gltf").meshes[0].primitives[0];
        EXPECT_EQ(loaded.indices, (std::vector<std::uint32_t>{2, 1, 0})) << "componentType " << type;
    }
}

TEST(Accessor, TriangleStripBecomesAListWithAlternatingWinding) {
    GltfWriter writer;
    Json primitive = {
        {"attributes",
         {{"POSITION", writer.addFloats({0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0}, "VEC3")}}},
        {"mode", 5}};
    writer.addMeshNode(primitive);
    const auto loaded = writer.load(testFolder() / "strip.gltf").meshes[0].primitives[0];
    // §3.7.2.1: p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}.
    EXPECT_EQ(loaded.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
}

TEST(Accessor, TriangleFanBecomesAList) {
    GltfWriter writer;
    Json primitive = {
        {"attributes", {{"POSITION", writer.addFloats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3")}}},
        {"indices", writer.addIndices({0, 1, 2, 3})},
        {"mode", 6}};
    writer.addMeshNode(primitive);
    const auto loaded = writer.load(testFolder() / "fan.gltf").meshes[0].primitives[0];
    // §3.7.2.1: p_i = {v_{i+1}, v_{i+2}, v_0}.
    EXPECT_EQ(loaded.indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
}

// glTF 2.0 §3.7.2.1: points and lines are drawn as lists; LINE_STRIP joins each vertex to the next,
// LINE_LOOP also the last to the first. No normals are made for them (they draw unlit without NORMAL).
TEST(Accessor, PointsAndLinesLoadAsLists) {
    GltfWriter writer;
    std::vector<Json> primitives;
    for (const int mode : {0, 1, 2, 3}) {
        Json primitive = trianglePrimitive(writer);
        primitive["mode"] = mode;
        primitives.push_back(primitive);
    }
    writer.push("meshes", {{"primitives", primitives}});
    const auto scene = writer.load(testFolder() / "modes.gltf");
    const auto& loaded = scene.meshes[0].primitives;
    ASSERT_EQ(loaded.size(), 4u);
    EXPECT_EQ(loaded[0].topology, scene::Topology::Points);
    EXPECT_TRUE(loaded[0].indices.empty()); // non-indexed: every vertex a point
    EXPECT_EQ(loaded[1].topology, scene::Topology::Lines);
    EXPECT_TRUE(loaded[1].indices.empty()); // 3 vertices: one line, the last vertex dropped (warned)
    EXPECT_EQ(loaded[2].indices, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 0}));
    EXPECT_EQ(loaded[3].indices, (std::vector<std::uint32_t>{0, 1, 1, 2}));
    for (const auto& primitive : loaded) {
        EXPECT_EQ(primitive.triangleCount(), 0u);
        EXPECT_TRUE(primitive.unlit());
    }
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("line list of 3 vertices is not a multiple of 2"), std::string::npos)
        << scene.warnings[0];
}

TEST(Accessor, VertexColorsAsFloatVec3AndNormalizedIntegers) {
    GltfWriter writer;
    Json rgb = trianglePrimitive(writer);
    rgb["attributes"]["COLOR_0"] = writer.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC3");
    Json rgba8 = trianglePrimitive(writer);
    rgba8["attributes"]["COLOR_0"] = writer.addAccessor(
        writer.addView(std::vector<std::uint8_t>{255, 0, 0, 51, 0, 255, 0, 255, 0, 0, 255, 0}), kUnsignedByte,
        3, "VEC4", {{"normalized", true}});
    Json rgb16 = trianglePrimitive(writer);
    rgb16["attributes"]["COLOR_0"] =
        writer.addAccessor(writer.addView(std::vector<std::uint16_t>{65535, 0, 0, 0, 65535, 0, 0, 0, 13107}),
                           kUnsignedShort, 3, "VEC3", {{"normalized", true}});
    writer.push("meshes", {{"primitives", Json::array({rgb, rgba8, rgb16})}});
    const auto scene = writer.load(testFolder() / "colors.gltf");
    const auto& primitives = scene.meshes[0].primitives;
    EXPECT_EQ(primitives[0].colors[0], glm::vec4(1, 0, 0, 1)); // RGB sources are opaque
    EXPECT_FLOAT_EQ(primitives[1].colors[0].w, 0.2f);
    EXPECT_EQ(primitives[1].colors[1], glm::vec4(0, 1, 0, 1));
    EXPECT_FLOAT_EQ(primitives[2].colors[2].z, 0.2f);
    EXPECT_FLOAT_EQ(primitives[2].colors[2].w, 1.0f);
}

TEST(Accessor, SeveralTexCoordSetsAndTangents) {
    GltfWriter writer;
    Json primitive = trianglePrimitive(writer);
    primitive["attributes"]["TEXCOORD_0"] = writer.addFloats({0, 0, 1, 0, 0, 1}, "VEC2");
    primitive["attributes"]["TEXCOORD_1"] = writer.addFloats({0.5f, 0.5f, 1, 1, 0, 0}, "VEC2");
    primitive["attributes"]["TANGENT"] = writer.addFloats({1, 0, 0, -1, 1, 0, 0, -1, 1, 0, 0, -1}, "VEC4");
    writer.addMeshNode(primitive);
    const auto loaded = writer.load(testFolder() / "sets.gltf").meshes[0].primitives[0];
    ASSERT_EQ(loaded.texCoords.size(), 2u);
    EXPECT_EQ(loaded.texCoords[1][0], glm::vec2(0.5f));
    EXPECT_EQ(loaded.tangents[2], glm::vec4(1, 0, 0, -1));
}

TEST(Accessor, SeveralPrimitivesPerMeshAndTheirMaterials) {
    GltfWriter writer;
    writer.push("materials", {{"name", "a"}});
    writer.push("materials", {{"name", "b"}});
    Json first = trianglePrimitive(writer);
    first["material"] = 1;
    writer.push("meshes", {{"name", "two"}, {"primitives", Json::array({first, trianglePrimitive(writer)})}});
    const auto scene = writer.load(testFolder() / "two.gltf");
    ASSERT_EQ(scene.meshes[0].primitives.size(), 2u);
    EXPECT_EQ(scene.meshes[0].name, "two");
    EXPECT_EQ(scene.meshes[0].primitives[0].material, 1);
    EXPECT_EQ(scene.meshes[0].primitives[1].material, -1);
}

TEST(Accessor, SameResultFromDataUriExternalBinAndGlb) {
    for (const auto storage : {BufferStorage::DataUri, BufferStorage::ExternalBin, BufferStorage::Glb}) {
        GltfWriter writer;
        Json primitive = trianglePrimitive(writer);
        primitive["indices"] = writer.addIndices({0, 2, 1});
        writer.addMeshNode(primitive);
        const auto file = testFolder() / (storage == BufferStorage::Glb ? "model.glb" : "model.gltf");
        const auto loaded = writer.load(file, storage).meshes.at(0).primitives.at(0);
        EXPECT_EQ(loaded.positions[1], glm::vec3(1, 0, 0));
        EXPECT_EQ(loaded.indices, (std::vector<std::uint32_t>{0, 2, 1}));
    }
}

} // namespace
} // namespace nacre::test
