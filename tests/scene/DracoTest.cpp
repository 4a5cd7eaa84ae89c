// KHR_draco_mesh_compression (engine/scene/gltf/DracoDecoder.h): the Khronos sample models' Draco
// variants load as their uncompressed twins, within the quantization of the Draco stream, and broken
// compressed data is a LoadError that names the primitive, never a crash.
#include "GltfWriter.h"
#include "scene/Gltf.h"
#include "scene/gltf/DracoMesh.h"
#include "support/TestNames.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace nacre::test {
namespace {

const std::filesystem::path MODELS = std::filesystem::path(NACRE_SHARED_ASSETS) / "gltf";

// The Draco stream quantizes each attribute to the number of bits its encoder chose, over the
// attribute's range; the file says which in the stream itself. A decoded position lies within one
// quantization step (range / (2^bits - 1)) of the encoder's input: half a step of rounding, and the
// sample files' encoders did not always start from exactly the uncompressed twin's positions (the Draco
// Duck's declared bounds differ from its twin's by 0.1 of 165 units). Normals (octahedral, 8 bits in
// the samples: at most 2^-6 between unit vectors) and texture coordinates (10 bits or more) get fixed
// bounds a step of 8 and 10 bits wide.
struct Twin {
    const char* model;
    const char* plain;
    const char* draco;
};

const Twin TWINS[] = {
    {"Box", "glTF/Box.gltf", "glTF-Draco/Box.gltf"},
    {"Duck", "glTF/Duck.gltf", "glTF-Draco/Duck.gltf"},
    {"CesiumMan", "glTF/CesiumMan.gltf", "glTF-Draco/CesiumMan.gltf"},
};
constexpr double NORMAL_STEP = 1.0 / 32.0; // two steps of an 8-bit octahedral code
constexpr double UV_STEP = 1.0 / 1024.0;

std::vector<std::uint8_t> readBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// The largest quantization step of the POSITION attribute over the file's compressed primitives, read
// from the Draco streams with the dequantization skipped (0 where a stream does not quantize).
double positionStep(const std::filesystem::path& gltfFile) {
    std::ifstream in(gltfFile);
    const Json gltf = Json::parse(in);
    const auto bin = readBytes(gltfFile.parent_path() / gltf["buffers"][0]["uri"].get<std::string>());
    double step = 0.0;
    for (const auto& mesh : gltf["meshes"])
        for (const auto& primitive : mesh["primitives"]) {
            const Json& draco = primitive["extensions"]["KHR_draco_mesh_compression"];
            const Json& view = gltf["bufferViews"][draco["bufferView"].get<int>()];
            const auto* data = bin.data() + view.value("byteOffset", 0);
            step = std::max(step, scene::gltf::DracoMesh::quantizationStep(
                                      data, view["byteLength"].get<std::size_t>(),
                                      draco["attributes"]["POSITION"].get<std::uint32_t>()));
        }
    return step;
}

struct Vertex {
    glm::dvec3 position, normal;
    glm::dvec2 uv;
};

// Every triangle corner of every primitive of every mesh, in order.
std::vector<Vertex> corners(const scene::Scene& scene) {
    std::vector<Vertex> result;
    for (const auto& mesh : scene.meshes)
        for (const auto& primitive : mesh.primitives) {
            auto vertex = [&](std::uint32_t i) {
                Vertex v;
                v.position = primitive.positions[i];
                v.normal = primitive.normals.empty() ? glm::dvec3(0.0) : glm::dvec3(primitive.normals[i]);
                v.uv = primitive.texCoords.empty() ? glm::dvec2(0.0) : glm::dvec2(primitive.texCoords[0][i]);
                return v;
            };
            if (primitive.indices.empty())
                for (std::uint32_t i = 0; i < primitive.positions.size(); ++i) result.push_back(vertex(i));
            else
                for (std::uint32_t i : primitive.indices) result.push_back(vertex(i));
        }
    return result;
}

class DracoTwinTest : public testing::TestWithParam<Twin> {};

TEST_P(DracoTwinTest, DecodesToTheUncompressedTwinWithinItsQuantization) {
    const Twin& twin = GetParam();
    const auto plainFile = MODELS / twin.model / twin.plain, dracoFile = MODELS / twin.model / twin.draco;
    if (!std::filesystem::exists(plainFile) || !std::filesystem::exists(dracoFile))
        GTEST_SKIP() << "no " << twin.model << " under " << MODELS;
    const scene::Scene plain = scene::loadGltf(plainFile), draco = scene::loadGltf(dracoFile);
    ASSERT_EQ(plain.meshes.size(), draco.meshes.size());
    const auto a = corners(plain), b = corners(draco);
    ASSERT_EQ(a.size(), b.size()) << "triangle corners";

    glm::dvec3 lo(1e300), hi(-1e300);
    for (const auto& v : a) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    const double side = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});

    // Draco reorders vertices and triangles: each decoded corner is matched with the uncompressed
    // corner nearest to it in position, normal and UV together, the position weighted most (corners
    // that share a position on a seam differ in normal or UV).
    double worstPosition = 0.0, worstNormal = 0.0, worstUv = 0.0;
    for (const auto& v : b) {
        double best = 1e300;
        std::size_t match = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const Vertex& u = a[i];
            const double d = 256.0 * glm::length(u.position - v.position) / side +
                             glm::length(u.normal - v.normal) + glm::length(u.uv - v.uv);
            if (d < best) best = d, match = i;
        }
        worstPosition = std::max(worstPosition, glm::length(a[match].position - v.position) / side);
        worstNormal = std::max(worstNormal, glm::length(a[match].normal - v.normal));
        worstUv = std::max(worstUv, glm::length(a[match].uv - v.uv));
    }
    const double step = positionStep(dracoFile);
    EXPECT_LE(worstPosition * side, std::max(step, 1e-6 * side)) << "one quantization step: " << step;
    EXPECT_LE(worstNormal, NORMAL_STEP);
    EXPECT_LE(worstUv, UV_STEP);
    std::printf("%s: worst position %.3g (quantization step %.3g), normal %.3g, uv %.3g\n", twin.model,
                worstPosition * side, step, worstNormal, worstUv);
}

INSTANTIATE_TEST_SUITE_P(SampleModels, DracoTwinTest, testing::ValuesIn(TWINS),
                         [](const testing::TestParamInfo<Twin>& param) {
                             return std::string(param.param.model);
                         });

// The Draco Box with its compressed bytes changed: each case must be a LoadError naming the
// extension's primitive (or the data), and never crash.
struct Corruption {
    const char* name;
    std::function<void(Json&, std::vector<std::uint8_t>&)> apply;
    const char* message;
};

const Corruption CORRUPTIONS[] = {
    {"truncated data",
     [](Json& gltf, std::vector<std::uint8_t>&) {
         gltf["bufferViews"][0]["byteLength"] = gltf["bufferViews"][0]["byteLength"].get<int>() / 3;
     },
     "cannot decode the Draco data"},
    {"zeroed data",
     [](Json&, std::vector<std::uint8_t>& bin) { std::fill(bin.begin(), bin.begin() + 40, 0); },
     "cannot decode the Draco data"},
    {"bad bufferView index",
     [](Json& gltf, std::vector<std::uint8_t>&) {
         gltf["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"] = 99;
     },
     "bufferView 99 out of range"},
    {"unknown attribute id",
     [](Json& gltf, std::vector<std::uint8_t>&) {
         gltf["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]
             ["NORMAL"] = 7;
     },
     "no attribute with id 7"},
    {"attribute without an accessor",
     [](Json& gltf, std::vector<std::uint8_t>&) {
         gltf["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]
             ["COLOR_0"] = 0;
     },
     "no COLOR_0 accessor"},
    {"vertex count other than the accessor's",
     [](Json& gltf, std::vector<std::uint8_t>&) {
         const int position = gltf["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
         gltf["accessors"][position]["count"] = 5;
     },
     "but the POSITION accessor declares 5"},
    {"index count other than the accessor's",
     [](Json& gltf, std::vector<std::uint8_t>&) {
         const int indices = gltf["meshes"][0]["primitives"][0]["indices"];
         gltf["accessors"][indices]["count"] = 3;
     },
     "but the indices accessor declares 3"},
    {"component count other than the accessor's",
     [](Json& gltf, std::vector<std::uint8_t>&) {
         const int normal = gltf["meshes"][0]["primitives"][0]["attributes"]["NORMAL"];
         gltf["accessors"][normal]["type"] = "VEC2";
     },
     "the accessor's type 2"},
    {"lines", [](Json& gltf, std::vector<std::uint8_t>&) { gltf["meshes"][0]["primitives"][0]["mode"] = 1; },
     "must be TRIANGLES or TRIANGLE_STRIP"},
};

class DracoCorruptionTest : public testing::TestWithParam<Corruption> {};

TEST_P(DracoCorruptionTest, IsALoadErrorThatSaysWhat) {
    const auto folder = MODELS / "Box" / "glTF-Draco";
    if (!std::filesystem::exists(folder / "Box.gltf")) GTEST_SKIP() << "no Draco Box under " << MODELS;
    std::ifstream in(folder / "Box.gltf");
    Json gltf = Json::parse(in);
    std::vector<std::uint8_t> bin = readBytes(folder / "Box.bin");
    GetParam().apply(gltf, bin);
    const auto out = testFolder();
    writeFile(out / "Box.bin", bin);
    writeFile(out / "Box.gltf", gltf.dump());
    const std::string message = loadErrorOf(out / "Box.gltf");
    EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
    EXPECT_NE(message.find("Box.gltf"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Cases, DracoCorruptionTest, testing::ValuesIn(CORRUPTIONS),
                         [](const testing::TestParamInfo<Corruption>& param) {
                             return nacre::test::testNameOf(param.param.name);
                         });

// A GLB (the loader rebuilds its container for tinygltf, DracoDecoder.h) decodes like the .gltf.
TEST(Draco, GlbLoadsAsTheGltf) {
    const auto folder = MODELS / "Box" / "glTF-Draco";
    if (!std::filesystem::exists(folder / "Box.gltf")) GTEST_SKIP() << "no Draco Box under " << MODELS;
    std::ifstream in(folder / "Box.gltf");
    Json gltf = Json::parse(in);
    std::vector<std::uint8_t> bin = readBytes(folder / "Box.bin");
    while (bin.size() % 4) bin.push_back(0);
    gltf["buffers"][0].erase("uri");
    gltf["buffers"][0]["byteLength"] = bin.size();
    const auto out = testFolder();
    writeFile(out / "Box.glb", makeGlb(gltf.dump(), bin));
    const scene::Scene fromGlb = scene::loadGltf(out / "Box.glb"),
                       fromGltf = scene::loadGltf(folder / "Box.gltf");
    ASSERT_EQ(fromGlb.meshes.size(), 1u);
    ASSERT_EQ(fromGlb.meshes[0].primitives.size(), 1u);
    EXPECT_EQ(fromGlb.meshes[0].primitives[0].indices, fromGltf.meshes[0].primitives[0].indices);
    EXPECT_EQ(fromGlb.meshes[0].primitives[0].positions, fromGltf.meshes[0].primitives[0].positions);
}

} // namespace
} // namespace nacre::test
