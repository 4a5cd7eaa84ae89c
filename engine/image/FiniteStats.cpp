#include "image/FiniteStats.h"

#include <cmath>
#include <limits>

namespace nacre::image {

FiniteStats finiteStats(const ImageF& image) {
    FiniteStats stats;
    stats.maxValue = -std::numeric_limits<float>::infinity();
    for (const float value : image.pixels) {
        if (std::isnan(value)) {
            ++stats.nanCount;
        } else if (std::isinf(value)) {
            ++stats.infCount;
        } else {
            if (value < 0.0f) ++stats.negativeCount;
            if (value > stats.maxValue) stats.maxValue = value;
        }
    }
    return stats;
}

} // namespace nacre::image
