// Issue 8, geometry that a file brings: NaN or infinite positions (that primitive dropped with a
// warning, the rest drawn) and an index value of 2^32 - 1 with fewer vertices (a clear error; nacre-shot
// exits 2 on it, tests/apps bad_input index-out-of-range). Files written by tests/scene/GltfWriter.
#include "../scene/GltfWriter.h"
#include "StiffFrames.h"
#include "support/GlContext.h"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>

namespace nacre::test {
namespace {

std::filesystem::path nonFinitePositionsFile() {
    GltfWriter writer;
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    Json good = trianglePrimitive(writer);
    Json withNan = {{"attributes", {{"POSITION", writer.addFloats({0, 0, 0, 1, 0, nan, 0, 1, 0}, "VEC3")}}}};
    Json withInf = {{"attributes", {{"POSITION", writer.addFloats({0, 0, 0, -inf, 0, 0, 0, 1, 0}, "VEC3")}}}};
    writer.push("meshes", {{"primitives", Json::array({withNan, good, withInf})}});
    writer.push("nodes", {{"mesh", 0}});
    writer.document["scenes"] = Json::array({{{"nodes", {0}}}});
    writer.document["scene"] = 0;
    return writer.write(testFolder() / "nonfinite.gltf");
}

TEST(StabilityLoaderTest, NonFinitePositionsDropThePrimitiveWithAWarning) {
    const scene::Scene scene = scene::loadGltf(nonFinitePositionsFile());
    ASSERT_EQ(scene.meshes.size(), 1u);
    ASSERT_EQ(scene.meshes[0].primitives.size(), 1u)
        << "the NaN and the Inf primitives are dropped, the good one kept";
    EXPECT_EQ(scene.meshes[0].primitives[0].positions[1], glm::vec3(1, 0, 0));
    int warned = 0;
    for (const auto& w : scene.warnings) {
        std::cout << "warning: " << w << "\n";
        if (w.find("is not finite") != std::string::npos && w.find("primitive skipped") != std::string::npos)
            ++warned;
    }
    EXPECT_EQ(warned, 2);
    bool namesPlaces = false;
    for (const auto& w : scene.warnings)
        namesPlaces =
            namesPlaces || w.find("meshes[0].primitives[2].attributes.POSITION") != std::string::npos;
    EXPECT_TRUE(namesPlaces);
}

class StabilityLoaderGLTest : public GlTest {};

TEST_F(StabilityLoaderGLTest, NonFinitePositionsTheRestIsDrawn) {
    const Frame frame = renderFile(nonFinitePositionsFile(), 64, 64);
    int covered = 0, bad = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) covered += frame.covered(x, y) ? 1 : 0;
    for (const auto* image : {&frame.radiance, &frame.position, &frame.normal, &frame.depth})
        for (float v : *image) bad += std::isfinite(v) ? 0 : 1;
    std::cout << "the good triangle covers " << covered << " pixels\n";
    EXPECT_GT(covered, 200);
    EXPECT_EQ(bad, 0);
}

TEST(StabilityLoaderTest, IndexValue2To32Minus1IsAClearError) {
    GltfWriter writer;
    Json primitive = trianglePrimitive(writer);
    const std::vector<std::uint32_t> indices = {0, 1, 0xFFFFFFFFu};
    primitive["indices"] = writer.addAccessor(writer.addView(indices), 5125, 3, "SCALAR");
    writer.addMeshNode(primitive);
    const auto file = writer.write(testFolder() / "index-max.gltf");
    const std::string message = loadErrorOf(file);
    std::cout << message << "\n";
    ASSERT_FALSE(message.empty());
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("index value 4294967295 at position 2 is >= the vertex count 3"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("meshes[0].primitives[0].indices"), std::string::npos) << message;
}

} // namespace
} // namespace nacre::test
