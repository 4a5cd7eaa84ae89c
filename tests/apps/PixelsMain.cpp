// nacre-pixels IMAGE
// Prints an image's pixels as text for the tests of nacre-shot (tests/apps/*.py): a first line
// "WIDTH HEIGHT CHANNELS", then one line per row (row 0 at the top) holding every channel value of
// every pixel, left to right, as floats with 9 significant digits (enough to round-trip a float).
// 8-bit files read as value / 255 (nacre::image::readImage). Exit: 0 ok, 2 error.

#include "image/Image.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: nacre-pixels IMAGE\n");
        return 2;
    }
    try {
        const nacre::image::ImageF image = nacre::image::readImage(argv[1]);
        std::printf("%d %d %d\n", image.width, image.height, image.channels);
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x)
                for (int c = 0; c < image.channels; ++c)
                    std::printf(x + c == 0 ? "%.9g" : " %.9g", static_cast<double>(image.at(x, y, c)));
            std::printf("\n");
        }
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "nacre-pixels: %s\n", error.what());
        return 2;
    }
}
