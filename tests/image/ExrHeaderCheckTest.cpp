// image/ExrHeaderCheck.h and readImage's pixel bound: an OpenEXR file that OpenImageIO writes passes
// the header walk, the same file with one attribute's size raised past its end (what fuzz-environment
// found: OpenEXR allocated the declared size first) or cut inside its headers is refused with the
// reason, and readImage refuses an image over its pixel bound before reading its pixels.
#include "image/ExrHeaderCheck.h"

#include "TestFolder.h"
#include "image/Image.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <vector>

namespace nacre::image::test {
namespace {

std::vector<std::uint8_t> readBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> smallExr() {
    ImageF image;
    image.width = 4;
    image.height = 2;
    image.channels = 3;
    image.pixels.assign(4 * 2 * 3, 0.5f);
    const auto file = freshTestFolder() / "small.exr";
    writeExrFloat(file, image);
    return readBytes(file);
}

// The offset of the int32 size of the attribute named `name` (the first header's).
std::size_t sizeFieldOf(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    std::size_t at = 8;
    for (;;) {
        const std::string attribute(reinterpret_cast<const char*>(bytes.data() + at));
        if (attribute.empty()) return 0;
        at += attribute.size() + 1;
        at += std::strlen(reinterpret_cast<const char*>(bytes.data() + at)) + 1;
        if (attribute == name) return at;
        std::int32_t size;
        std::memcpy(&size, bytes.data() + at, 4);
        at += 4 + static_cast<std::size_t>(size);
    }
}

TEST(ExrHeaderCheck, AFileOpenImageIOWritesPasses) {
    const auto bytes = smallExr();
    ASSERT_TRUE(startsWithExrMagic(bytes));
    EXPECT_FALSE(exrHeaderProblem(bytes).has_value()) << *exrHeaderProblem(bytes);
}

TEST(ExrHeaderCheck, AnAttributeSizePastTheEndIsRefused) {
    auto bytes = smallExr();
    const std::size_t field = sizeFieldOf(bytes, "compression");
    ASSERT_GT(field, 0u);
    const std::int32_t huge = 1845493780; // the size fuzz-environment's input declared
    std::memcpy(bytes.data() + field, &huge, 4);
    const auto problem = exrHeaderProblem(bytes);
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("declares 1845493780 bytes"), std::string::npos) << *problem;

    const auto file = freshTestFolder() / "huge-attribute.exr";
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    try {
        (void)readImage(file);
        FAIL() << "read";
    } catch (const ImageError& error) {
        EXPECT_NE(std::string(error.what()).find("malformed OpenEXR headers"), std::string::npos)
            << error.what();
    }
}

TEST(ExrHeaderCheck, ANegativeSizeIsRefused) {
    auto bytes = smallExr();
    const std::size_t field = sizeFieldOf(bytes, "channels");
    ASSERT_GT(field, 0u);
    const std::int32_t negative = -5;
    std::memcpy(bytes.data() + field, &negative, 4);
    EXPECT_TRUE(exrHeaderProblem(bytes).has_value());
}

TEST(ExrHeaderCheck, HeadersCutShortAreRefused) {
    const auto bytes = smallExr();
    for (const std::size_t keep : {std::size_t{6}, std::size_t{9}, std::size_t{40}, std::size_t{120}}) {
        const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(keep));
        EXPECT_TRUE(exrHeaderProblem(cut).has_value()) << keep << " bytes";
    }
}

// The second finding: a 518-byte file whose data window is 4128769 pixels wide made OpenEXR allocate
// 396 MB of decompression buffers at open. The data window, channel count and tiles are bounded.
TEST(ExrHeaderCheck, AWideDataWindowIsRefusedBeforeOpening) {
    auto bytes = smallExr();
    const std::size_t field = sizeFieldOf(bytes, "dataWindow");
    ASSERT_GT(field, 0u);
    const std::int32_t xMax = 4128768; // the finding's width - 1
    std::memcpy(bytes.data() + field + 4 + 8, &xMax, 4);
    const auto problem = exrHeaderProblem(bytes);
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("a scanline of 4128769 pixels x 3 channels"), std::string::npos) << *problem;
    // Within the line bound but over a pixel limit: refused with the limit named.
    const std::int32_t narrow = 3;
    std::memcpy(bytes.data() + field + 4 + 8, &narrow, 4);
    EXPECT_FALSE(exrHeaderProblem(bytes).has_value());
    const auto limited = exrHeaderProblem(bytes, 7);
    ASSERT_TRUE(limited.has_value());
    EXPECT_NE(limited->find("4x2 pixels, over the limit of 7"), std::string::npos) << *limited;
}

TEST(ExrHeaderCheck, NotAnExrFile) {
    const std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G'};
    EXPECT_FALSE(startsWithExrMagic(png));
    EXPECT_TRUE(exrHeaderProblem(png).has_value());
}

TEST(ReadImage, RefusesAnImageOverItsPixelBound) {
    const auto folder = freshTestFolder();
    const std::vector<std::uint8_t> pixels(16 * 8 * 3, 100);
    writePng8(folder / "16x8.png", 16, 8, 3, pixels.data());
    EXPECT_EQ(readImage(folder / "16x8.png", 128).width, 16);
    try {
        (void)readImage(folder / "16x8.png", 127);
        FAIL() << "read";
    } catch (const ImageError& error) {
        EXPECT_NE(std::string(error.what()).find("16x8 pixels, over the limit of 127"), std::string::npos)
            << error.what();
    }
}

} // namespace
} // namespace nacre::image::test
