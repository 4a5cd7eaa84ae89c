// nacre-imgstats IMAGE [--require-finite] [--require-non-negative] [--require-max-at-least V]
//                [--pixel X Y]...
// Prints how many channel values are NaN, infinite or negative, the largest finite value, and the
// largest finite color value (alpha excluded) with the pixel that holds it; --pixel prints one
// pixel's channels. The --require options turn the numbers into a verdict.
// Exit: 0 ok, 1 when a --require check fails, 2 error (usage, unreadable file, pixel outside).

#include "ToolArguments.h"
#include "image/FiniteStats.h"
#include "image/Image.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace {

using nacre::tools::UsageError;

constexpr const char* usage =
    "usage: nacre-imgstats IMAGE [--require-finite] [--require-non-negative] [--require-max-at-least V]\n"
    "                      [--pixel X Y]...\n"
    "  --require-finite          exit 1 when any value is NaN or infinite\n"
    "  --require-non-negative    exit 1 when any finite value is below 0\n"
    "  --require-max-at-least V  exit 1 when the largest finite color value (alpha excluded; an 8-bit\n"
    "                            image reads as value/255) is below V, or there is none\n"
    "  --pixel X Y               print the channels of pixel (X, Y), row 0 at the top\n";

struct Options {
    std::string path;
    bool requireFinite = false;
    bool requireNonNegative = false;
    bool requireMax = false;
    float minimumMax = 0.0f;
    std::vector<std::pair<int, int>> pixels;
};

int takeInt(nacre::tools::ToolArguments& arguments, const std::string& name) {
    const float value = arguments.takeFloat(name);
    if (value != std::floor(value) || value < 0.0f || value > 1e8f)
        throw UsageError(name + ": expected a pixel coordinate, got " + std::to_string(value));
    return static_cast<int>(value);
}

Options parse(int argc, char** argv) {
    nacre::tools::ToolArguments arguments(argc, argv);
    Options options;
    while (!arguments.done()) {
        const std::string argument = arguments.take();
        if (argument == "--require-finite") {
            options.requireFinite = true;
        } else if (argument == "--require-non-negative") {
            options.requireNonNegative = true;
        } else if (argument == "--require-max-at-least") {
            options.requireMax = true;
            options.minimumMax = arguments.takeFloat(argument);
        } else if (argument == "--pixel") {
            const int x = takeInt(arguments, "--pixel");
            const int y = takeInt(arguments, "--pixel");
            options.pixels.emplace_back(x, y);
        } else if (argument.starts_with("--")) {
            throw UsageError("unknown option " + argument);
        } else if (options.path.empty()) {
            options.path = argument;
        } else {
            throw UsageError("expected one image, got a second: " + argument);
        }
    }
    if (options.path.empty()) throw UsageError("expected an image");
    return options;
}

// Color channels: all but the last of a 2- or 4-channel image (gray + alpha, RGBA).
int colorChannels(const nacre::image::ImageF& image) {
    return image.channels == 2 || image.channels == 4 ? image.channels - 1 : image.channels;
}

int run(const Options& options) {
    const nacre::image::ImageF image = nacre::image::readImage(options.path);
    const nacre::image::FiniteStats stats = nacre::image::finiteStats(image);

    float colorMax = -std::numeric_limits<float>::infinity();
    int maxX = -1, maxY = -1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < colorChannels(image); ++c) {
                const float value = image.at(x, y, c);
                if (std::isfinite(value) && value > colorMax) colorMax = value, maxX = x, maxY = y;
            }

    std::printf("%s: %dx%d with %d channels: nan=%zu inf=%zu negative=%zu max=%g color-max=%g at (%d,%d)",
                options.path.c_str(), image.width, image.height, image.channels, stats.nanCount,
                stats.infCount, stats.negativeCount, static_cast<double>(stats.maxValue),
                static_cast<double>(colorMax), maxX, maxY);
    bool pass = true;
    if (options.requireFinite) {
        std::printf(" -> %s", stats.allFinite() ? "FINITE" : "NOT FINITE");
        pass = pass && stats.allFinite();
    }
    if (options.requireNonNegative) {
        std::printf(" -> %s", stats.negativeCount == 0 ? "NON-NEGATIVE" : "NEGATIVE VALUES");
        pass = pass && stats.negativeCount == 0;
    }
    if (options.requireMax) {
        const bool bright = colorMax >= options.minimumMax; // false when there is no finite value
        std::printf(" -> color-max %s %g", bright ? ">=" : "BELOW", static_cast<double>(options.minimumMax));
        pass = pass && bright;
    }
    std::printf("\n");
    for (const auto& [x, y] : options.pixels) {
        if (x >= image.width || y >= image.height)
            throw UsageError("--pixel " + std::to_string(x) + " " + std::to_string(y) + " is outside the " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
        std::printf("pixel (%d,%d):", x, y);
        for (int c = 0; c < image.channels; ++c) std::printf(" %g", static_cast<double>(image.at(x, y, c)));
        std::printf("\n");
    }
    return pass ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const UsageError& error) {
        std::fprintf(stderr, "nacre-imgstats: %s\n%s", error.what(), usage);
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "nacre-imgstats: %s\n", error.what());
        return 2;
    }
}
