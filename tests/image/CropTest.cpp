#include "image/Crop.h"

#include <gtest/gtest.h>

namespace nacre::image {
namespace {

// 5x4, 2 channels: channel 0 holds x, channel 1 holds y, so every value says where it came from.
ImageF coordinates() {
    ImageF image;
    image.width = 5;
    image.height = 4;
    image.channels = 2;
    image.pixels.resize(40);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            image.at(x, y, 0) = static_cast<float>(x);
            image.at(x, y, 1) = static_cast<float>(y);
        }
    }
    return image;
}

TEST(CropImage, KeepsExactlyTheRectangle) {
    const ImageF cropped = cropImage(coordinates(), {2, 1, 3, 2});
    ASSERT_EQ(cropped.width, 3);
    ASSERT_EQ(cropped.height, 2);
    ASSERT_EQ(cropped.channels, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 3; ++x) {
            EXPECT_EQ(cropped.at(x, y, 0), static_cast<float>(x + 2));
            EXPECT_EQ(cropped.at(x, y, 1), static_cast<float>(y + 1));
        }
    }
}

TEST(CropImage, TheWholeImageIsItsOwnCrop) {
    EXPECT_EQ(cropImage(coordinates(), {0, 0, 5, 4}).pixels, coordinates().pixels);
}

TEST(CropImage, RejectsRectanglesOutsideOrEmpty) {
    EXPECT_THROW(cropImage(coordinates(), {3, 0, 3, 1}), ImageError);  // past the right edge
    EXPECT_THROW(cropImage(coordinates(), {0, 3, 1, 2}), ImageError);  // past the bottom
    EXPECT_THROW(cropImage(coordinates(), {-1, 0, 2, 2}), ImageError); // negative origin
    EXPECT_THROW(cropImage(coordinates(), {0, 0, 0, 2}), ImageError);  // empty
}

} // namespace
} // namespace nacre::image
