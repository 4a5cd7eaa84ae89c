#include "image/Compare.h"

#include <cmath>
#include <limits>
#include <string>

namespace nacre::image {

namespace {

bool sameShape(const ImageF& a, const ImageF& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels;
}

std::string shapeText(const ImageF& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
           std::to_string(image.channels);
}

// Absolute difference in which every non-finite mismatch counts as infinitely large: NaN would
// otherwise compare false against every threshold and slip through as a pass.
double channelDifference(float a, float b) {
    if (a == b) return 0.0;
    if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
    return std::abs(static_cast<double>(a) - static_cast<double>(b));
}

} // namespace

CompareResult compareImages(const ImageF& a, const ImageF& b, const CompareThresholds& thresholds) {
    CompareResult result;
    if (!sameShape(a, b)) {
        result.sizeMismatch = true;
        result.passed = false;
        return result;
    }
    double sum = 0.0;
    double sumOfSquares = 0.0;
    std::size_t failingPixels = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            bool pixelFails = false;
            for (int c = 0; c < a.channels; ++c) {
                const double difference = channelDifference(a.at(x, y, c), b.at(x, y, c));
                sum += difference;
                sumOfSquares += difference * difference;
                pixelFails = pixelFails || difference > thresholds.failThreshold;
                if (difference > result.max || (result.maxX < 0 && difference == result.max)) {
                    result.max = difference;
                    result.maxX = x;
                    result.maxY = y;
                }
            }
            if (pixelFails) ++failingPixels;
        }
    }
    const std::size_t pixelCount = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    const std::size_t valueCount = pixelCount * static_cast<std::size_t>(a.channels);
    if (valueCount > 0) {
        result.mean = sum / static_cast<double>(valueCount);
        result.rms = std::sqrt(sumOfSquares / static_cast<double>(valueCount));
        result.fractionOverThreshold = static_cast<double>(failingPixels) / static_cast<double>(pixelCount);
    }
    result.passed =
        result.fractionOverThreshold <= thresholds.failFraction && result.max <= thresholds.hardFailThreshold;
    return result;
}

ImageF diffImage(const ImageF& a, const ImageF& b, float scale) {
    if (!sameShape(a, b)) {
        throw ImageError("cannot diff images of different shapes: " + shapeText(a) + " vs " + shapeText(b));
    }
    ImageF diff = a;
    for (std::size_t i = 0; i < diff.pixels.size(); ++i) {
        const bool isAlpha = a.channels == 4 && i % 4 == 3;
        diff.pixels[i] =
            isAlpha ? 1.0f : static_cast<float>(channelDifference(a.pixels[i], b.pixels[i]) * scale);
    }
    return diff;
}

} // namespace nacre::image
