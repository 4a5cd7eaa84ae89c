#include "image/Crop.h"

#include <algorithm>
#include <string>

namespace nacre::image {

ImageF cropImage(const ImageF& image, const PixelRect& rect) {
    const bool inside = rect.width > 0 && rect.height > 0 && rect.x >= 0 && rect.y >= 0 &&
                        rect.x + rect.width <= image.width && rect.y + rect.height <= image.height;
    if (!inside) {
        throw ImageError("crop " + std::to_string(rect.width) + "x" + std::to_string(rect.height) + "+" +
                         std::to_string(rect.x) + "+" + std::to_string(rect.y) + " is not inside a " +
                         std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
    }
    ImageF cropped;
    cropped.width = rect.width;
    cropped.height = rect.height;
    cropped.channels = image.channels;
    cropped.pixels.resize(static_cast<std::size_t>(rect.width) * static_cast<std::size_t>(rect.height) *
                          static_cast<std::size_t>(image.channels));
    const auto rowLength = static_cast<std::ptrdiff_t>(rect.width) * image.channels;
    for (int row = 0; row < rect.height; ++row) {
        const auto source =
            image.pixels.begin() + static_cast<std::ptrdiff_t>(image.index(rect.x, rect.y + row, 0));
        std::copy(source, source + rowLength,
                  cropped.pixels.begin() + static_cast<std::ptrdiff_t>(cropped.index(0, row, 0)));
    }
    return cropped;
}

} // namespace nacre::image
