// Writes must never leave a half-written file that looks valid, nor a temporary behind.

#include "TestFolder.h"
#include "image/Image.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace nacre::image {
namespace {

const std::vector<std::uint8_t> grey2x2(2 * 2 * 3, 128);

ImageF rgbImage(float value) {
    ImageF image;
    image.width = 2;
    image.height = 2;
    image.channels = 3;
    image.pixels.assign(12, value);
    return image;
}

void expectMessageNames(const ImageError& error, const std::filesystem::path& path) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
}

TEST(AtomicWrite, IntoAMissingFolderThrowsAndCreatesNothing) {
    const auto folder = test::freshTestFolder();
    const auto target = folder / "no-such-folder" / "out.png";
    try {
        writePng8(target, 2, 2, 3, grey2x2.data());
        FAIL() << "write into a missing folder succeeded";
    } catch (const ImageError& error) {
        expectMessageNames(error, target);
    }
    EXPECT_TRUE(test::folderEntries(folder).empty());
}

TEST(AtomicWrite, UnsupportedExtensionThrowsAndLeavesTheFolderEmpty) {
    const auto folder = test::freshTestFolder();
    const auto target = folder / "out.not-an-image-format";
    try {
        writePng8(target, 2, 2, 3, grey2x2.data());
        FAIL() << "write with an unknown extension succeeded";
    } catch (const ImageError& error) {
        expectMessageNames(error, target);
    }
    EXPECT_TRUE(test::folderEntries(folder).empty());
}

TEST(AtomicWrite, FailedRenameRemovesTheTemporaryAndKeepsTheTarget) {
    // A folder where the file should go: encoding and writing the temporary succeed, and only the
    // final rename fails, which is the path that must clean up after a complete temporary.
    const auto folder = test::freshTestFolder();
    const auto target = folder / "out.png";
    std::filesystem::create_directory(target);
    std::filesystem::create_directory(target / "kept");
    try {
        writePng8(target, 2, 2, 3, grey2x2.data());
        FAIL() << "write over a non-empty folder succeeded";
    } catch (const ImageError& error) {
        expectMessageNames(error, target);
    }
    EXPECT_EQ(test::folderEntries(folder), std::vector<std::filesystem::path>{target});
    EXPECT_TRUE(std::filesystem::is_directory(target / "kept"));
}

TEST(AtomicWrite, InvalidImageLeavesAnExistingTargetUntouched) {
    const auto folder = test::freshTestFolder();
    const auto target = folder / "out.exr";
    writeExrFloat(target, rgbImage(0.25f));
    ImageF broken = rgbImage(1.0f);
    broken.pixels.pop_back();
    EXPECT_THROW(writeExrFloat(target, broken), ImageError);
    EXPECT_EQ(readImage(target).pixels, rgbImage(0.25f).pixels);
    EXPECT_EQ(test::folderEntries(folder), std::vector<std::filesystem::path>{target});
}

TEST(AtomicWrite, SuccessfulOverwriteReplacesTheFileAndLeavesNoTemporary) {
    const auto folder = test::freshTestFolder();
    const auto target = folder / "out.exr";
    writeExrFloat(target, rgbImage(0.25f));
    writeExrFloat(target, rgbImage(4.0f));
    EXPECT_EQ(readImage(target).pixels, rgbImage(4.0f).pixels);
    EXPECT_EQ(test::folderEntries(folder), std::vector<std::filesystem::path>{target});
}

TEST(AtomicWrite, PngRejectsBadShapesBeforeTouchingTheDisk) {
    const auto folder = test::freshTestFolder();
    EXPECT_THROW(writePng8(folder / "zero.png", 0, 2, 3, grey2x2.data()), ImageError);
    EXPECT_THROW(writePng8(folder / "five.png", 2, 2, 5, grey2x2.data()), ImageError);
    EXPECT_THROW(writePng8(folder / "null.png", 2, 2, 3, nullptr), ImageError);
    EXPECT_TRUE(test::folderEntries(folder).empty());
}

} // namespace
} // namespace nacre::image
