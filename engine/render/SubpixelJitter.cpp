#include "render/SubpixelJitter.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nacre::render {

double radicalInverse(int base, int index) {
    double inverse = 0.0;
    double digitWeight = 1.0 / static_cast<double>(base);
    for (int rest = index; rest > 0; rest /= base) {
        inverse += static_cast<double>(rest % base) * digitWeight;
        digitWeight /= static_cast<double>(base);
    }
    return inverse;
}

std::vector<glm::dvec2> subpixelPattern(int sampleCount) {
    if (sampleCount < 1)
        throw std::invalid_argument("a frame needs at least one sample, not " + std::to_string(sampleCount));
    if (sampleCount == 1) return {glm::dvec2(0.0)};
    std::vector<glm::dvec2> pattern;
    pattern.reserve(static_cast<std::size_t>(sampleCount));
    // Index 0 is the origin in every base: the sequence starts at 1 (Halton points 1..N).
    glm::dvec2 centroid(0.0);
    for (int index = 1; index <= sampleCount; ++index) {
        pattern.emplace_back(radicalInverse(2, index) - 0.5, radicalInverse(3, index) - 0.5);
        centroid += pattern.back() / static_cast<double>(sampleCount);
    }
    // Into [-1/2, 1/2) again: one step back or forth at most (the centroid lies inside the pixel).
    const auto wrap = [](double v) { return v >= 0.5 ? v - 1.0 : v < -0.5 ? v + 1.0 : v; };
    for (glm::dvec2& offset : pattern) offset = {wrap(offset.x - centroid.x), wrap(offset.y - centroid.y)};
    return pattern;
}

int nearestToCenter(const std::vector<glm::dvec2>& pattern) {
    int nearest = 0;
    for (std::size_t i = 1; i < pattern.size(); ++i)
        if (glm::dot(pattern[i], pattern[i]) <
            glm::dot(pattern[static_cast<std::size_t>(nearest)], pattern[static_cast<std::size_t>(nearest)]))
            nearest = static_cast<int>(i);
    return nearest;
}

CameraView jitteredView(const CameraView& view, const glm::dvec2& offsetPixels, int width, int height) {
    CameraView jittered = view;
    // clip' = T clip with T translating x by tx w and y by ty w: NDC moves by (tx, ty) whatever w is.
    // The image point at center + offset must land on the center: NDC x moves by -2 dx / width, and
    // NDC y (up) by +2 dy / height for an offset dy down the rows.
    const double tx = -2.0 * offsetPixels.x / static_cast<double>(width);
    const double ty = 2.0 * offsetPixels.y / static_cast<double>(height);
    glm::dmat4 translate(1.0);
    translate[3][0] = tx;
    translate[3][1] = ty;
    jittered.projection = glm::mat4(translate * glm::dmat4(view.projection));
    return jittered;
}

} // namespace nacre::render
