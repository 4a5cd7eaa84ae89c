#pragma once
// Cutting a rectangle out of an image: golden tests that only care about part of a render (the
// MASK boxes of AlphaBlendModeTest) compare that part alone.

#include "image/Image.h"

namespace nacre::image {

struct PixelRect {
    int x = 0; // left column
    int y = 0; // top row (row 0 is the top of the image)
    int width = 0;
    int height = 0;
};

// The pixels of `rect`, which must lie inside `image` and be non-empty; throws ImageError otherwise.
ImageF cropImage(const ImageF& image, const PixelRect& rect);

} // namespace nacre::image
