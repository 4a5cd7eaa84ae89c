// nacre-imgcompare ACTUAL EXPECTED [--fail T] [--fail-fraction F] [--hard-fail H] [--diff DIFF.png]
//                  [--diff-scale S]
// Compares two images the way idiff does and prints one line of metrics and the verdict.
// Exit: 0 pass, 1 fail (including a size mismatch), 2 error (usage, unreadable file).

#include "ToolArguments.h"
#include "image/Compare.h"
#include "image/Image.h"

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

namespace {

using nacre::tools::UsageError;

constexpr const char* usage =
    "usage: nacre-imgcompare ACTUAL EXPECTED [--fail T] [--fail-fraction F] [--hard-fail H]\n"
    "                        [--diff DIFF.png] [--diff-scale S]\n"
    "  --fail T           a pixel fails when a channel differs by more than T (default 0.02)\n"
    "  --fail-fraction F  FAIL when more than F (0..1) of the pixels fail (default 0.001)\n"
    "  --hard-fail H      FAIL when any channel differs by more than H (default 0.25)\n"
    "  --diff DIFF.png    on FAIL, write |ACTUAL - EXPECTED| * S as an 8-bit PNG\n"
    "  --diff-scale S     scale of the difference picture (default 4)\n";

struct Options {
    std::string actual;
    std::string expected;
    nacre::image::CompareThresholds thresholds;
    std::optional<std::string> diffPath;
    float diffScale = 4.0f;
    bool helpRequested = false;
};

Options parse(int argc, char** argv) {
    nacre::tools::ToolArguments arguments(argc, argv);
    Options options;
    std::vector<std::string> positional;
    while (!arguments.done()) {
        const std::string argument = arguments.take();
        if (argument == "--fail") {
            options.thresholds.failThreshold = arguments.takeFloat(argument);
        } else if (argument == "--fail-fraction") {
            options.thresholds.failFraction = arguments.takeFloat(argument);
        } else if (argument == "--hard-fail") {
            options.thresholds.hardFailThreshold = arguments.takeFloat(argument);
        } else if (argument == "--diff") {
            options.diffPath = arguments.takeValue(argument);
        } else if (argument == "--diff-scale") {
            options.diffScale = arguments.takeFloat(argument);
        } else if (argument == "-h" || argument == "--help") {
            options.helpRequested = true;
        } else if (argument.starts_with("--")) {
            throw UsageError("unknown option " + argument);
        } else {
            positional.push_back(argument);
        }
    }
    if (options.helpRequested) return options;
    if (positional.size() != 2) throw UsageError("expected two images, ACTUAL and EXPECTED");
    options.actual = positional[0];
    options.expected = positional[1];
    return options;
}

std::string shape(const nacre::image::ImageF& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height) + " with " +
           std::to_string(image.channels) + " channels";
}

int run(const Options& options) {
    if (options.helpRequested) {
        std::fputs(usage, stdout);
        return 0;
    }
    const nacre::image::ImageF actual = nacre::image::readImage(options.actual);
    const nacre::image::ImageF expected = nacre::image::readImage(options.expected);
    const nacre::image::CompareResult result =
        nacre::image::compareImages(actual, expected, options.thresholds);
    if (result.sizeMismatch) {
        std::printf("size mismatch: %s is %s, %s is %s -> FAIL\n", options.actual.c_str(),
                    shape(actual).c_str(), options.expected.c_str(), shape(expected).c_str());
        return 1;
    }
    std::printf("mean=%.6f rms=%.6f max=%.6f at (%d,%d) over=%.4f%% -> %s\n", result.mean, result.rms,
                result.max, result.maxX, result.maxY, result.fractionOverThreshold * 100.0,
                result.passed ? "PASS" : "FAIL");
    if (!result.passed && options.diffPath) {
        const nacre::image::ImageF diff = nacre::image::diffImage(actual, expected, options.diffScale);
        const std::vector<std::uint8_t> bytes = nacre::image::quantizeToUint8(diff);
        nacre::image::writePng8(*options.diffPath, diff.width, diff.height, diff.channels, bytes.data());
        std::printf("difference (x%g) written to %s\n", static_cast<double>(options.diffScale),
                    options.diffPath->c_str());
    }
    return result.passed ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const UsageError& error) {
        std::fprintf(stderr, "nacre-imgcompare: %s\n%s", error.what(), usage);
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "nacre-imgcompare: %s\n", error.what());
        return 2;
    }
}
