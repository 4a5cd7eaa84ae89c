// Every Khronos sample model under NACRE_SHARED_ASSETS/gltf loads, or is refused for one of the
// reasons listed here: the extensions Nacre does not support yet. The list is held both ways: a
// refusal for any other reason fails, and so does a listed reason no model is refused for any more
// (remove it from the list when its support lands).
#include "scene/Gltf.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <string>

namespace nacre::test {
namespace {

struct Refusal {
    const char* extension;
    const char* message; // what the loader's error says
};

// KHR_texture_basisu: AnisotropyBarnLamp's textures point at KTX2 images directly, with no PNG or
// JPEG to fall back to; Debian 12 has no KTX2 library, so it stays refused.
const Refusal REFUSALS[] = {
    {"KHR_texture_basisu", "KTX2 data (KHR_texture_basisu)"},
};

std::vector<std::filesystem::path> sampleFiles(const std::filesystem::path& root) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
        if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(SampleModels, AllLoadOrAreRefusedForAListedReason) {
    const std::filesystem::path root = std::filesystem::path(NACRE_SHARED_ASSETS) / "gltf";
    if (!std::filesystem::is_directory(root)) GTEST_SKIP() << "no sample models at " << root;
    const auto files = sampleFiles(root);
    ASSERT_FALSE(files.empty());
    std::map<std::string, int> refusedFor;
    for (const auto& file : files) {
        SCOPED_TRACE(file.string());
        try {
            const auto scene = nacre::scene::loadGltf(file);
            EXPECT_FALSE(scene.scenes.empty());
            const auto flat = nacre::scene::flatten(scene, scene.defaultScene);
            EXPECT_FALSE(flat.meshes.empty());
            for (const auto& image : scene.images)
                EXPECT_EQ(image.rgba.size(), static_cast<std::size_t>(image.width) * image.height * 4);
        } catch (const nacre::scene::LoadError& error) {
            const std::string message = error.what();
            const auto listed =
                std::find_if(std::begin(REFUSALS), std::end(REFUSALS), [&](const Refusal& refusal) {
                    return message.find(refusal.message) != std::string::npos;
                });
            if (listed == std::end(REFUSALS))
                ADD_FAILURE() << "refused for a reason not listed: " << message;
            else
                ++refusedFor[listed->extension];
        }
    }
    for (const Refusal& refusal : REFUSALS)
        EXPECT_GT(refusedFor[refusal.extension], 0)
            << "no sample model is refused for " << refusal.extension << " any more: take it off the list";
}

} // namespace
} // namespace nacre::test
