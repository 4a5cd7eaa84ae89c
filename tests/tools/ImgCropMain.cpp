// nacre-imgcrop INPUT OUTPUT X Y WIDTH HEIGHT
// Writes the WIDTHxHEIGHT rectangle at (X, Y) (row 0 at the top) of INPUT to OUTPUT: an 8-bit PNG,
// or a float EXR when OUTPUT ends in .exr. Exit: 0 ok, 2 error.

#include "ToolArguments.h"
#include "image/Crop.h"
#include "image/Image.h"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using nacre::tools::UsageError;

constexpr const char* usage = "usage: nacre-imgcrop INPUT OUTPUT X Y WIDTH HEIGHT\n";

int parseInt(const std::string& name, const std::string& text) {
    std::size_t consumed = 0;
    int value = 0;
    try {
        value = std::stoi(text, &consumed);
    } catch (const std::exception&) {
        throw UsageError(name + ": '" + text + "' is not an integer");
    }
    if (consumed != text.size()) throw UsageError(name + ": '" + text + "' is not an integer");
    return value;
}

int run(int argc, char** argv) {
    nacre::tools::ToolArguments arguments(argc, argv);
    std::vector<std::string> values;
    while (!arguments.done()) values.push_back(arguments.take());
    if (values.size() != 6) throw UsageError("expected 6 arguments");
    const nacre::image::PixelRect rect{parseInt("X", values[2]), parseInt("Y", values[3]),
                                       parseInt("WIDTH", values[4]), parseInt("HEIGHT", values[5])};
    const nacre::image::ImageF cropped = nacre::image::cropImage(nacre::image::readImage(values[0]), rect);
    const std::string& output = values[1];
    if (output.ends_with(".exr")) {
        nacre::image::writeExrFloat(output, cropped);
    } else {
        const std::vector<std::uint8_t> bytes = nacre::image::quantizeToUint8(cropped);
        nacre::image::writePng8(output, cropped.width, cropped.height, cropped.channels, bytes.data());
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const UsageError& error) {
        std::fprintf(stderr, "nacre-imgcrop: %s\n%s", error.what(), usage);
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "nacre-imgcrop: %s\n", error.what());
        return 2;
    }
}
