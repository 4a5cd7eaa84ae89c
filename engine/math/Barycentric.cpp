#include "math/Barycentric.h"

namespace nacre::math {

std::optional<glm::vec3> barycentric(const glm::vec3& x, const glm::vec3& v0, const glm::vec3& v1,
                                     const glm::vec3& v2) {
    const glm::vec3 e1 = v1 - v0;
    const glm::vec3 e2 = v2 - v0;
    const glm::vec3 n = glm::cross(e1, e2);
    const float nLength2 = glm::dot(n, n);
    const float sineBound = MIN_TRIANGLE_SINE * glm::length(e1) * glm::length(e2);
    if (!(nLength2 > sineBound * sineBound)) return std::nullopt; // also catches NaN and zero edges
    const glm::vec3 a = n / nLength2;
    return glm::vec3(glm::dot(glm::cross(v2 - v1, x - v1), a), glm::dot(glm::cross(v0 - v2, x - v2), a),
                     glm::dot(glm::cross(v1 - v0, x - v0), a));
}

} // namespace nacre::math
