#include "spatial/PixelRay.h"

#include <cmath>
#include <limits>

namespace nacre::spatial {

Ray pixelRay(const glm::dvec3& eye, const glm::dmat3& worldFromCamera, const glm::mat4& projection,
             bool orthographic, int width, int height, double x, double y) {
    const double ndcX = (x + 0.5) / width * 2.0 - 1.0;
    const double ndcY = 1.0 - (y + 0.5) / height * 2.0;
    const glm::dmat4 cameraFromClip = glm::inverse(glm::dmat4(projection));
    const glm::dvec4 nearClip =
        cameraFromClip * glm::dvec4(ndcX, ndcY, 1.0, 1.0); // reversed Z: near at depth 1
    const glm::dvec4 farClip = cameraFromClip * glm::dvec4(ndcX, ndcY, 0.0, 1.0);
    const glm::dvec3 nearPoint = glm::dvec3(nearClip) / nearClip.w;
    // An infinite far plane maps depth 0 to w = 0: a direction, not a point.
    constexpr double MIN_W = 1e-300;
    const bool farFinite = std::abs(farClip.w) > MIN_W;
    const glm::dvec3 farPoint = farFinite ? glm::dvec3(farClip) / farClip.w : glm::dvec3(0.0);
    Ray ray;
    if (orthographic) {
        const glm::dvec3 span = farPoint - nearPoint;
        ray.origin = eye + worldFromCamera * nearPoint;
        ray.direction = glm::normalize(worldFromCamera * span);
        ray.tMin = 0.0;
        ray.tMax = glm::length(span);
    } else {
        ray.origin = eye;
        ray.direction = glm::normalize(worldFromCamera * nearPoint);
        ray.tMin = glm::length(nearPoint);
        ray.tMax = farFinite ? glm::length(farPoint) : std::numeric_limits<double>::infinity();
    }
    return ray;
}

} // namespace nacre::spatial
