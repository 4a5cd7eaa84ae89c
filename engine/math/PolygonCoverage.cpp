#include "math/PolygonCoverage.h"

#include <algorithm>
#include <cmath>

namespace nacre::math {
namespace {

// The part of `polygon` where coordinate `axis` is >= bound (keepAbove) or <= bound.
std::vector<glm::dvec2> clipAgainst(const std::vector<glm::dvec2>& polygon, int axis, double bound,
                                    bool keepAbove) {
    std::vector<glm::dvec2> out;
    const auto inside = [&](const glm::dvec2& p) { return keepAbove ? p[axis] >= bound : p[axis] <= bound; };
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
        const bool aIn = inside(a), bIn = inside(b);
        if (aIn) out.push_back(a);
        if (aIn != bIn) {
            const double t = (bound - a[axis]) / (b[axis] - a[axis]); // b[axis] != a[axis]: they straddle
            glm::dvec2 crossing = a + t * (b - a);
            crossing[axis] = bound; // exactly on the edge, whatever the rounding of t
            out.push_back(crossing);
        }
    }
    return out;
}

} // namespace

double signedArea(const std::vector<glm::dvec2>& polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return 0.5 * twice;
}

double convexAreaInBox(const std::vector<glm::dvec2>& polygon, const glm::dvec2& lo, const glm::dvec2& hi) {
    std::vector<glm::dvec2> clipped = polygon;
    for (int axis = 0; axis < 2 && !clipped.empty(); ++axis) {
        clipped = clipAgainst(clipped, axis, lo[axis], true);
        if (!clipped.empty()) clipped = clipAgainst(clipped, axis, hi[axis], false);
    }
    return clipped.size() < 3 ? 0.0 : std::abs(signedArea(clipped));
}

std::vector<double> convexPolygonCoverage(const std::vector<glm::dvec2>& polygon, int width, int height) {
    std::vector<double> coverage(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0);
    if (polygon.size() < 3) return coverage;
    glm::dvec2 lo = polygon[0], hi = polygon[0];
    for (const glm::dvec2& p : polygon) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Only the pixels of the polygon's bounding box can be covered.
    const int x0 = std::max(0, static_cast<int>(std::floor(lo.x))),
              x1 = std::min(width - 1, static_cast<int>(std::floor(hi.x)));
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y))),
              y1 = std::min(height - 1, static_cast<int>(std::floor(hi.y)));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(x)] =
                std::min(1.0, convexAreaInBox(polygon, glm::dvec2(x, y), glm::dvec2(x + 1, y + 1)));
    return coverage;
}

glm::dvec2 clipToImage(const glm::dvec4& clip, int width, int height) {
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {(ndc.x * 0.5 + 0.5) * static_cast<double>(width),
            (0.5 - ndc.y * 0.5) * static_cast<double>(height)};
}

} // namespace nacre::math
