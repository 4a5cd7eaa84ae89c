#pragma once
// Where the samples of a supersampled frame fall inside their pixel, and the camera that puts one
// there. A sample is a whole frame rendered through a projection translated by a fraction of a pixel
// (jitteredView): the rasterizer still samples each pixel's center, which now sees the point of the
// unjittered image at center + offset. N such frames averaged with equal weights are the pixel's box
// filter estimated at N points: exact supersampling, without an N-times larger G-buffer
// (docs/antialiasing.md).
//
// The pattern is the Halton sequence in bases 2 and 3 (Halton 1964; the pattern temporal
// anti-aliasing commonly jitters by, e.g. Karis 2014), points 1..N, moved so that their centroid is
// the pixel's center: a low-discrepancy set whose estimate of the box filter is not shifted by a
// fraction of a pixel (Halton's first two points average to (-1/8, 0): the 2-sample image would sit
// 1/8 pixel left of the one-sample image and of the AOVs). One sample is the pixel's center.

#include "render/CameraView.h"

#include <glm/glm.hpp>
#include <vector>

namespace nacre::render {

// The radical inverse of `index` in `base` (index >= 0): its digits mirrored about the point, in [0, 1).
double radicalInverse(int base, int index);

// The offsets of an N-sample frame, in pixels from the pixel's center, x right and y down as image
// rows go, each coordinate in [-1/2, 1/2): (0, 0) for N = 1, otherwise Halton(2, 3) points 1..N
// minus 1/2, then moved by minus their centroid, wrapping around the pixel (a Cranley-Patterson
// rotation: the set stays as well spread). Their mean is (0, 0) but where a point wraps (N = 93, 94,
// 253, 255, 256 up to 256), and then within 1/N. Throws std::invalid_argument for N < 1.
std::vector<glm::dvec2> subpixelPattern(int sampleCount);

// The index of the pattern's offset nearest the pixel's center (the first of equals): the sample
// whose value the AOVs that never blend take (position, normal, depth, ids: aovBlendsAcrossSamples).
int nearestToCenter(const std::vector<glm::dvec2>& pattern);

// `view` seen so that each pixel's center samples the unjittered image at center + offset (pixels, x
// right, y down) in a width x height frame: the projection preceded by a translation of clip space by
// -2 offset / size (y's sign flipped: clip y points up). Exact for perspective and orthographic
// cameras (clip x and y translate in proportion to w).
CameraView jitteredView(const CameraView& view, const glm::dvec2& offsetPixels, int width, int height);

} // namespace nacre::render
