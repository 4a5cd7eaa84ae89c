// nacre-imgstats IMAGE [--require-finite]
// Prints how many channel values are NaN, infinite or negative, and the largest finite value.
// Exit: 0 ok, 1 when --require-finite and a NaN or infinity is present, 2 error (usage, unreadable file).

#include "ToolArguments.h"
#include "image/FiniteStats.h"
#include "image/Image.h"

#include <cstdio>
#include <exception>
#include <string>

namespace {

using nacre::tools::UsageError;

constexpr const char* usage = "usage: nacre-imgstats IMAGE [--require-finite]\n"
                              "  --require-finite  exit 1 when any value is NaN or infinite\n";

struct Options {
    std::string path;
    bool requireFinite = false;
};

Options parse(int argc, char** argv) {
    nacre::tools::ToolArguments arguments(argc, argv);
    Options options;
    while (!arguments.done()) {
        const std::string argument = arguments.take();
        if (argument == "--require-finite") {
            options.requireFinite = true;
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

int run(const Options& options) {
    const nacre::image::ImageF image = nacre::image::readImage(options.path);
    const nacre::image::FiniteStats stats = nacre::image::finiteStats(image);
    std::printf("%s: %dx%d with %d channels: nan=%zu inf=%zu negative=%zu max=%g", options.path.c_str(),
                image.width, image.height, image.channels, stats.nanCount, stats.infCount,
                stats.negativeCount, static_cast<double>(stats.maxValue));
    if (options.requireFinite) std::printf(" -> %s", stats.allFinite() ? "FINITE" : "NOT FINITE");
    std::printf("\n");
    return options.requireFinite && !stats.allFinite() ? 1 : 0;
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
