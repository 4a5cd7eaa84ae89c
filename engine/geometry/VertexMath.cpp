#include "VertexMath.h"

#include <algorithm>
#include <cmath>

namespace nacre::geometry {

namespace {
// Below this ratio |e1 x e2| / (longest edge)^2 a triangle is treated as having no area: float
// positions carry about 7 significant digits, so smaller cross products are rounding noise.
constexpr double kRelativeAreaEpsilon = 1e-10;
} // namespace

bool isFiniteVector(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::dvec3 anyPerpendicular(const glm::dvec3& v) {
    const double length = glm::length(v);
    if (!isFiniteVector(v) || length == 0.0) return {1.0, 0.0, 0.0};
    const glm::dvec3 a = glm::abs(v / length);
    const glm::dvec3 axis = (a.x <= a.y && a.x <= a.z) ? glm::dvec3(1, 0, 0)
                            : (a.y <= a.z)             ? glm::dvec3(0, 1, 0)
                                                       : glm::dvec3(0, 0, 1);
    return glm::normalize(glm::cross(v, axis));
}

bool isZeroArea(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const double longest2 =
        std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    const double crossLength = glm::length(glm::cross(b - a, c - a));
    return !(crossLength > kRelativeAreaEpsilon * longest2); // also true for NaN
}

glm::dvec3 faceNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    if (!isZeroArea(a, b, c)) return glm::normalize(glm::cross(b - a, c - a));
    const glm::dvec3 edges[] = {b - a, c - b, a - c};
    const glm::dvec3* longest =
        std::max_element(std::begin(edges), std::end(edges),
                         [](const auto& x, const auto& y) { return glm::dot(x, x) < glm::dot(y, y); });
    if (isFiniteVector(*longest) && glm::dot(*longest, *longest) > 0.0) return anyPerpendicular(*longest);
    return {0.0, 0.0, 1.0};
}

double cornerAngle(const glm::dvec3& corner, const glm::dvec3& next, const glm::dvec3& previous) {
    const glm::dvec3 toNext = next - corner;
    const glm::dvec3 toPrevious = previous - corner;
    const double lengths = glm::length(toNext) * glm::length(toPrevious);
    if (!(lengths > 0.0) || !std::isfinite(lengths)) return 0.0;
    return std::acos(std::clamp(glm::dot(toNext, toPrevious) / lengths, -1.0, 1.0));
}

} // namespace nacre::geometry
