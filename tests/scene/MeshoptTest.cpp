// EXT_meshopt_compression and KHR_mesh_quantization (engine/scene/gltf/MeshoptDecoder.h): a grid
// mesh compressed here with libmeshoptimizer's own encoder loads exactly as its uncompressed twin
// (the codec is lossless), the OCTAHEDRAL filter's normals within the quantization they declare, and
// broken compressed views are LoadErrors naming the view.
#include "GltfWriter.h"
#include "scene/Gltf.h"
#include "support/TestNames.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <string>
#include <vector>

namespace nacre::test {
namespace {

// A 6x5 grid of vertices on a bumpy surface: positions, unit normals, texture coordinates, and two
// triangles a cell.
struct Grid {
    std::vector<float> positions, normals, uvs;
    std::vector<std::uint32_t> indices;
    int vertices = 0;
};

Grid grid() {
    Grid g;
    const int nx = 6, ny = 5;
    for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
            const float h = 0.1f * std::sin(float(x)) * std::cos(float(y));
            g.positions.insert(g.positions.end(), {float(x), float(y), h});
            const glm::vec3 n =
                glm::normalize(glm::vec3(-0.1f * std::cos(float(x)) * std::cos(float(y)),
                                         0.1f * std::sin(float(x)) * std::sin(float(y)), 1.0f));
            g.normals.insert(g.normals.end(), {n.x, n.y, n.z});
            g.uvs.insert(g.uvs.end(), {float(x) / (nx - 1), float(y) / (ny - 1)});
        }
    for (int y = 0; y + 1 < ny; ++y)
        for (int x = 0; x + 1 < nx; ++x) {
            const std::uint32_t a = std::uint32_t(y * nx + x), b = a + 1, c = a + nx, d = c + 1;
            g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
        }
    g.vertices = nx * ny;
    return g;
}

std::vector<std::uint8_t> encodeVertices(const void* data, std::size_t count, std::size_t stride) {
    std::vector<std::uint8_t> out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), data, count, stride));
    return out;
}

std::vector<std::uint8_t> encodeTriangles(const std::vector<std::uint32_t>& indices, std::size_t vertices) {
    std::vector<std::uint8_t> out(meshopt_encodeIndexBufferBound(indices.size(), vertices));
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

// The grid as a glTF: the uncompressed twin (compressed false), or each view compressed into buffer 0
// with the views themselves over a fallback buffer 1 that has no data. `octahedral`: normals as
// KHR_mesh_quantization BYTE normalized VEC3 (stride 4), through the OCTAHEDRAL filter.
struct Layout {
    bool compressed = true;
    bool octahedral = false;
    std::function<void(Json&)> edit; // applied to the document before writing
};

std::filesystem::path writeGrid(const std::string& name, const Layout& layout) {
    const Grid g = grid();
    GltfWriter writer;
    Json views = Json::array();
    std::size_t fallbackOffset = 0;
    // One view: raw bytes, their stride and count, the meshopt mode and filter.
    auto view = [&](const void* raw, std::size_t stride, std::size_t count, const char* mode,
                    const char* filter, bool vertexStride) {
        const std::size_t bytes = stride * count;
        if (!layout.compressed) return writer.addView(raw, bytes, vertexStride ? int(stride) : 0);
        const std::vector<std::uint8_t> encoded = std::string(mode) == "ATTRIBUTES"
                                                      ? encodeVertices(raw, count, stride)
                                                      : encodeTriangles(g.indices, std::size_t(g.vertices));
        const int source = writer.addView(encoded); // the compressed bytes, in buffer 0
        const std::size_t at = writer.document["bufferViews"][source]["byteOffset"];
        Json extension = {{"buffer", 0},          {"byteOffset", at}, {"byteLength", encoded.size()},
                          {"byteStride", stride}, {"count", count},   {"mode", mode}};
        if (std::string(filter) != "NONE") extension["filter"] = filter;
        Json compressed = {{"buffer", 1},
                           {"byteOffset", fallbackOffset},
                           {"byteLength", bytes},
                           {"extensions", {{"EXT_meshopt_compression", extension}}}};
        if (vertexStride) compressed["byteStride"] = stride;
        fallbackOffset += (bytes + 3) / 4 * 4;
        writer.push("bufferViews", compressed);
        return int(writer.document["bufferViews"].size()) - 1;
    };
    const int positions = view(g.positions.data(), 12, std::size_t(g.vertices), "ATTRIBUTES", "NONE", true);
    const int uvs = view(g.uvs.data(), 8, std::size_t(g.vertices), "ATTRIBUTES", "NONE", true);
    int normalAccessor = 0;
    if (layout.octahedral) {
        // The encoder reads 4 floats a vector (the fourth is kept as is in the fourth byte).
        std::vector<float> normals4;
        for (int i = 0; i < g.vertices; ++i)
            normals4.insert(normals4.end(),
                            {g.normals[3 * i], g.normals[3 * i + 1], g.normals[3 * i + 2], 1.0f});
        std::vector<std::int8_t> octahedral(std::size_t(g.vertices) * 4);
        meshopt_encodeFilterOct(octahedral.data(), std::size_t(g.vertices), 4, 8, normals4.data());
        const int normals = view(octahedral.data(), 4, std::size_t(g.vertices), "ATTRIBUTES",
                                 layout.compressed ? "OCTAHEDRAL" : "NONE", true);
        normalAccessor = writer.addAccessor(normals, 5120, g.vertices, "VEC3", {{"normalized", true}});
    } else {
        const int normals = view(g.normals.data(), 12, std::size_t(g.vertices), "ATTRIBUTES", "NONE", true);
        normalAccessor = writer.addAccessor(normals, 5126, g.vertices, "VEC3");
    }
    const int indices = view(g.indices.data(), 4, g.indices.size(), "TRIANGLES", "NONE", false);
    writer.addMeshNode({{"attributes",
                         {{"POSITION", writer.addAccessor(positions, 5126, g.vertices, "VEC3")},
                          {"NORMAL", normalAccessor},
                          {"TEXCOORD_0", writer.addAccessor(uvs, 5126, g.vertices, "VEC2")}}},
                        {"indices", writer.addAccessor(indices, 5125, int(g.indices.size()), "SCALAR")}});
    Json document = writer.document;
    std::vector<std::uint8_t> bin = writer.bin;
    while (bin.size() % 4) bin.push_back(0);
    document["buffers"] = Json::array(
        {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    document["extensionsUsed"] = Json::array();
    if (layout.compressed) {
        document["buffers"].push_back({{"byteLength", fallbackOffset},
                                       {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
        document["extensionsUsed"].push_back("EXT_meshopt_compression");
        document["extensionsRequired"] = {"EXT_meshopt_compression"};
    }
    if (layout.octahedral) document["extensionsUsed"].push_back("KHR_mesh_quantization");
    if (layout.edit) layout.edit(document);
    const auto file = testFolder() / (name + ".gltf");
    writeFile(file, document.dump());
    return file;
}

const scene::Primitive& onlyPrimitive(const scene::Scene& scene) {
    EXPECT_EQ(scene.meshes.size(), 1u);
    return scene.meshes.at(0).primitives.at(0);
}

TEST(Meshopt, DecodesExactlyToTheUncompressedTwin) {
    const scene::Scene plain = scene::loadGltf(writeGrid("plain", {false, false, {}}));
    const scene::Scene packed = scene::loadGltf(writeGrid("packed", {true, false, {}}));
    const auto &a = onlyPrimitive(plain), &b = onlyPrimitive(packed);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.texCoords, b.texCoords);
    // The index codec keeps each triangle and its winding but may rotate its corners: compare each
    // triangle from its smallest index.
    auto canonical = [](std::vector<std::uint32_t> indices) {
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
            while (indices[t] > indices[t + 1] || indices[t] > indices[t + 2])
                std::rotate(indices.begin() + long(t), indices.begin() + long(t) + 1,
                            indices.begin() + long(t) + 3);
        return indices;
    };
    EXPECT_EQ(canonical(a.indices), canonical(b.indices));
    EXPECT_EQ(b.indices.size(), grid().indices.size());
}

TEST(Meshopt, OctahedralNormalsAreTheQuantizedTwinsWithinTheirBits) {
    // The uncompressed twin holds the same 8-bit octahedral codes, read as BYTE normalized
    // (KHR_mesh_quantization) without the filter: the filter's output must be the unit vectors those
    // codes stand for, within the 8-bit encoding's step.
    const scene::Scene packed = scene::loadGltf(writeGrid("octahedral", {true, true, {}}));
    const auto& b = onlyPrimitive(packed);
    const Grid g = grid();
    ASSERT_EQ(b.normals.size(), std::size_t(g.vertices));
    for (std::size_t i = 0; i < b.normals.size(); ++i) {
        const glm::vec3 exact(g.normals[3 * i], g.normals[3 * i + 1], g.normals[3 * i + 2]);
        EXPECT_LE(glm::length(b.normals[i] - exact), 2.0f / 127.0f) << "vertex " << i;
    }
}

struct Corruption {
    const char* name;
    std::function<void(Json&)> edit;
    const char* message;
};

Json& extensionOf(Json& document, int view) {
    return document["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
}
// The compressed POSITION view: the second view (the first holds its compressed bytes).
constexpr int POSITION_VIEW = 1;

const Corruption CORRUPTIONS[] = {
    {"truncated bytes", [](Json& d) { extensionOf(d, POSITION_VIEW)["byteLength"] = 5; }, "cannot decode"},
    {"source buffer out of range", [](Json& d) { extensionOf(d, POSITION_VIEW)["buffer"] = 7; },
     "buffer 7 out of range"},
    {"bytes past the buffer", [](Json& d) { extensionOf(d, POSITION_VIEW)["byteOffset"] = 1 << 20; },
     "the compressed bytes end at byte"},
    {"unknown mode", [](Json& d) { extensionOf(d, POSITION_VIEW)["mode"] = "POINTS"; },
     "unknown mode \"POINTS\""},
    {"unknown filter", [](Json& d) { extensionOf(d, POSITION_VIEW)["filter"] = "LOG"; },
     "unknown filter \"LOG\""},
    {"stride not a multiple of 4", [](Json& d) { extensionOf(d, POSITION_VIEW)["byteStride"] = 6; },
     "multiple of 4"},
    {"count larger than the view", [](Json& d) { extensionOf(d, POSITION_VIEW)["count"] = 1000; },
     "exceeds the view's byteLength"},
    {"a decompression bomb",
     [](Json& d) {
         extensionOf(d, POSITION_VIEW)["count"] = 1 << 30;
         d["bufferViews"][POSITION_VIEW]["byteLength"] = std::uint64_t(12) << 30;
         d["buffers"][1]["byteLength"] = std::uint64_t(13) << 30;
     },
     "over the limit of"},
    {"missing count", [](Json& d) { extensionOf(d, POSITION_VIEW).erase("count"); }, "must be given"},
};

class MeshoptCorruptionTest : public testing::TestWithParam<Corruption> {};

TEST_P(MeshoptCorruptionTest, IsALoadErrorNamingTheView) {
    const auto file = writeGrid("broken", {true, false, GetParam().edit});
    const std::string message = loadErrorOf(file);
    EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
    EXPECT_NE(message.find("bufferViews[1]"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Cases, MeshoptCorruptionTest, testing::ValuesIn(CORRUPTIONS),
                         [](const testing::TestParamInfo<Corruption>& param) {
                             return nacre::test::testNameOf(param.param.name);
                         });

} // namespace
} // namespace nacre::test
