// Every Khronos sample model under NACRE_SHARED_ASSETS/gltf loads, or fails for a stated reason.
#include "scene/Gltf.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

std::vector<std::filesystem::path> sampleFiles(const std::filesystem::path& root) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
        if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(SampleModels, AllLoadOrFailWithAStatedReason) {
    const std::filesystem::path root = std::filesystem::path(NACRE_SHARED_ASSETS) / "gltf";
    if (!std::filesystem::is_directory(root)) GTEST_SKIP() << "no sample models at " << root;
    const auto files = sampleFiles(root);
    ASSERT_FALSE(files.empty());
    std::size_t loaded = 0;
    for (const auto& file : files) {
        SCOPED_TRACE(file.string());
        try {
            const auto scene = nacre::scene::loadGltf(file);
            ++loaded;
            EXPECT_FALSE(scene.scenes.empty());
            const auto flat = nacre::scene::flatten(scene, scene.defaultScene);
            EXPECT_FALSE(flat.meshes.empty());
            for (const auto& image : scene.images)
                EXPECT_EQ(image.rgba.size(), static_cast<std::size_t>(image.width) * image.height * 4);
        } catch (const nacre::scene::LoadError& error) {
            // The only model Nacre cannot show: it requires the archived spec-gloss workflow.
            EXPECT_NE(
                std::string(error.what()).find("required extension KHR_materials_pbrSpecularGlossiness"),
                std::string::npos)
                << error.what();
        }
    }
    EXPECT_GE(loaded + 1, files.size());
}

} // namespace
} // namespace nacre::test
