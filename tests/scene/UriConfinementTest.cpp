// The second line of URI confinement: the file system callbacks tinygltf opens every file through.
#include "scene/gltf/UriConfinement.h"

#include <gtest/gtest.h>

namespace nacre::scene::gltf {
namespace {

TEST(PercentDecode, DecodesEscapesAndLeavesBrokenOnesAlone) {
    EXPECT_EQ(percentDecode("a%20b%2E%2e"), "a b..");
    EXPECT_EQ(percentDecode("100%"), "100%");
    EXPECT_EQ(percentDecode("%zz%4"), "%zz%4");
}

TEST(ConfinementViolation, RelativeInsideIsFineEscapesAreNot) {
    EXPECT_FALSE(confinementViolation("textures/a.png").has_value());
    EXPECT_FALSE(confinementViolation("a/../b.bin").has_value());
    EXPECT_TRUE(confinementViolation("../b.bin").has_value());
    EXPECT_TRUE(confinementViolation("a/../../b.bin").has_value());
    EXPECT_TRUE(confinementViolation("..\\b.bin").has_value());
    EXPECT_TRUE(confinementViolation("/etc/passwd").has_value());
    EXPECT_TRUE(confinementViolation("C:/Windows/win.ini").has_value());
    EXPECT_TRUE(confinementViolation("http://example.com/a.bin").has_value());
    EXPECT_TRUE(confinementViolation("").has_value());
    EXPECT_TRUE(confinementViolation(".").has_value());
}

TEST(ConfinedFileSystem, RefusesPathsOutsideTheRootAndRecordsWhy) {
    const auto root = std::filesystem::path(NACRE_TEST_OUTPUT_DIR) / "scene" / "ConfinedFileSystem";
    std::filesystem::create_directories(root);
    ConfinedFileSystem fileSystem(root);
    auto callbacks = fileSystem.callbacks();
    const std::string base = fileSystem.rootForTinygltf() + "/";

    EXPECT_EQ(callbacks.ExpandFilePath(base + "../outside.bin", callbacks.user_data), "");
    ASSERT_EQ(fileSystem.violations().size(), 1u);
    EXPECT_NE(fileSystem.violations()[0].find("../outside.bin"), std::string::npos);

    // tinygltf's fallback search of the working directory finds nothing, and is no violation.
    EXPECT_EQ(callbacks.ExpandFilePath("./inside.bin", callbacks.user_data), "");
    EXPECT_EQ(fileSystem.violations().size(), 1u);

    EXPECT_EQ(callbacks.ExpandFilePath(base + "a/../inside.bin", callbacks.user_data), base + "inside.bin");
    EXPECT_FALSE(callbacks.FileExists("/etc/passwd", callbacks.user_data));
    std::vector<unsigned char> bytes;
    std::string error;
    EXPECT_FALSE(callbacks.ReadWholeFile(&bytes, &error, "/etc/passwd", callbacks.user_data));
    EXPECT_FALSE(error.empty());
    EXPECT_FALSE(callbacks.WriteWholeFile(&error, base + "x.bin", {1, 2}, callbacks.user_data));
}

} // namespace
} // namespace nacre::scene::gltf
