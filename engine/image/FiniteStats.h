#pragma once
// Counts of values a renderer must never produce. The stiff-case tests (roughness 0, lights on a
// surface, huge intensities, degenerate geometry) require an HDR render with no NaN or infinity.

#include "image/Image.h"

#include <cstddef>

namespace nacre::image {

struct FiniteStats {
    std::size_t nanCount = 0;      // channel values that are NaN
    std::size_t infCount = 0;      // channel values that are +infinity or -infinity
    std::size_t negativeCount = 0; // finite channel values below 0 (radiance is never negative)
    float maxValue = 0.0f;         // largest finite value; -infinity when there is none
    bool allFinite() const { return nanCount == 0 && infCount == 0; }
};

FiniteStats finiteStats(const ImageF& image);

} // namespace nacre::image
