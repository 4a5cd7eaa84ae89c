#include "TestFolder.h"
#include "image/Image.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

namespace nacre::image {
namespace {

// Every byte value appears, in every channel, so a transfer function or an alpha (un)premultiply
// anywhere on the way would change some of them.
std::vector<std::uint8_t> allByteValues(int width, int height, int channels) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width * height * channels));
    for (std::size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = static_cast<std::uint8_t>((i * 7 + i / 3) % 256);
    return bytes;
}

class PngRoundTrip : public testing::TestWithParam<int> {};

TEST_P(PngRoundTrip, ReadsBackValueOver255WithTopRowFirst) {
    const int channels = GetParam();
    const int width = 37, height = 23; // odd sizes catch row-stride mistakes
    const std::vector<std::uint8_t> bytes = allByteValues(width, height, channels);
    const auto path = test::freshTestFolder() / "round-trip.png";

    writePng8(path, width, height, channels, bytes.data());
    const ImageF image = readImage(path);

    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, height);
    ASSERT_EQ(image.channels, channels);
    ASSERT_EQ(image.pixels.size(), bytes.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        ASSERT_EQ(image.pixels[i], static_cast<float>(bytes[i]) / 255.0f) << "value " << i;
    }
    EXPECT_EQ(quantizeToUint8(image), bytes);
}

INSTANTIATE_TEST_SUITE_P(Channels, PngRoundTrip, testing::Values(1, 2, 3, 4));

TEST(PngRoundTrip, RowZeroIsTheTopOfTheFile) {
    // One white row at the top of a black image: a bottom-up writer or reader would move it.
    const int width = 4, height = 3;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width * height), 0);
    for (int x = 0; x < width; ++x) bytes[static_cast<std::size_t>(x)] = 255;
    const auto path = test::freshTestFolder() / "top-row.png";
    writePng8(path, width, height, 1, bytes.data());
    const ImageF image = readImage(path);
    EXPECT_EQ(image.at(0, 0, 0), 1.0f);
    EXPECT_EQ(image.at(0, height - 1, 0), 0.0f);
}

class ExrRoundTrip : public testing::TestWithParam<int> {};

TEST_P(ExrRoundTrip, IsBitExactForHdrValues) {
    ImageF image;
    image.width = 19;
    image.height = 11;
    image.channels = GetParam();
    image.pixels.resize(static_cast<std::size_t>(image.width * image.height * image.channels));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        // Negative, tiny, HDR-large and non-dyadic values: a half-float or lossy path would round them.
        image.pixels[i] = (static_cast<float>(i) - 100.0f) * 1.37e-3f * static_cast<float>(1 + i % 5 * 1000);
    }
    image.pixels[1] = std::numeric_limits<float>::max();
    image.pixels[2] = std::numeric_limits<float>::denorm_min();
    const auto path = test::freshTestFolder() / "round-trip.exr";

    writeExrFloat(path, image);
    const ImageF back = readImage(path);

    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    ASSERT_EQ(back.channels, image.channels);
    EXPECT_EQ(back.pixels, image.pixels);
}

INSTANTIATE_TEST_SUITE_P(RgbAndRgba, ExrRoundTrip, testing::Values(3, 4));

TEST(ExrWrite, RejectsChannelCountsOtherThanRgbOrRgba) {
    ImageF image;
    image.width = 2;
    image.height = 2;
    image.channels = 2;
    image.pixels.assign(8, 0.5f);
    const auto path = test::freshTestFolder() / "two-channels.exr";
    EXPECT_THROW(writeExrFloat(path, image), ImageError);
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ExrWrite, RejectsAPixelBufferOfTheWrongSize) {
    ImageF image;
    image.width = 4;
    image.height = 4;
    image.channels = 3;
    image.pixels.assign(47, 0.5f); // one short
    EXPECT_THROW(writeExrFloat(test::freshTestFolder() / "short.exr", image), ImageError);
}

TEST(ReadImage, MissingFileThrowsImageErrorNamingTheFile) {
    const auto path = test::freshTestFolder() / "does-not-exist.png";
    try {
        readImage(path);
        FAIL() << "readImage returned for a missing file";
    } catch (const ImageError& error) {
        EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    }
}

TEST(ReadImage, GarbageFileThrowsImageError) {
    const auto path = test::freshTestFolder() / "garbage.png";
    {
        std::FILE* file = std::fopen(path.c_str(), "wb");
        ASSERT_NE(file, nullptr);
        std::fputs("this is not a PNG", file);
        std::fclose(file);
    }
    EXPECT_THROW(readImage(path), ImageError);
}

TEST(Quantize, ClampsAndRoundsAndMapsNanToZero) {
    ImageF image;
    image.width = 6;
    image.height = 1;
    image.channels = 1;
    image.pixels = {-1.0f, 0.0f, 0.5f / 255.0f + 1e-4f, 0.5f, 2.0f, std::numeric_limits<float>::quiet_NaN()};
    EXPECT_EQ(quantizeToUint8(image), (std::vector<std::uint8_t>{0, 0, 1, 128, 255, 0}));
}

} // namespace
} // namespace nacre::image
