#pragma once
// idiff-style comparison of two images: error metrics, a pass/fail verdict and a picture of the
// difference. Used by the golden-image tests (nacre-imgcompare) and by tests that check renders.

#include "image/Image.h"

namespace nacre::image {

struct CompareThresholds {
    // A pixel fails when any channel differs by more than this (absolute, in file units: 0.02 is
    // about 5/255 in an 8-bit PNG).
    float failThreshold = 0.02f;
    // The comparison fails when more than this fraction (0..1) of the pixels fail...
    float failFraction = 0.001f;
    // ...or when any single channel differs by more than this.
    float hardFailThreshold = 0.25f;
};

struct CompareResult {
    double mean = 0.0; // mean absolute difference over every channel of every pixel
    double rms = 0.0;  // root mean square of the same differences
    double max = 0.0;  // largest absolute difference...
    int maxX = -1;     // ...and the pixel holding it (-1 when there is none)
    int maxY = -1;
    double fractionOverThreshold = 0.0; // fraction (0..1) of pixels with a channel over failThreshold
    bool sizeMismatch = false;          // width, height or channel count differ: metrics are not computed
    bool passed = false;
};

// Compares channel by channel. Equal values (even equal infinities) differ by 0; any other pair
// involving NaN or infinity differs by +infinity, so a non-finite pixel always fails hard.
CompareResult compareImages(const ImageF& a, const ImageF& b, const CompareThresholds& thresholds);

// |a - b| * scale per channel, same shape as the inputs, for looking at the difference. A fourth
// (alpha) channel is set to 1 so the picture is opaque; alpha differences still count in
// compareImages. Throws ImageError when the shapes differ.
ImageF diffImage(const ImageF& a, const ImageF& b, float scale);

} // namespace nacre::image
