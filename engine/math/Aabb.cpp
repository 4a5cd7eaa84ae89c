#include "math/Aabb.h"

namespace nacre::math {

void Aabb::expand(const glm::vec3& point) {
    min = glm::min(min, point);
    max = glm::max(max, point);
}

void Aabb::expand(const Aabb& other) {
    if (other.isEmpty()) return;
    min = glm::min(min, other.min);
    max = glm::max(max, other.max);
}

bool Aabb::contains(const glm::vec3& point) const {
    return glm::all(glm::lessThanEqual(min, point)) && glm::all(glm::lessThanEqual(point, max));
}

Aabb transformAabb(const Aabb& box, const glm::mat4& m) {
    if (box.isEmpty()) return Aabb{};
    glm::vec3 lo(m[3]); // the translation
    glm::vec3 hi(m[3]);
    for (int j = 0; j < 3; ++j) {
        const glm::vec3 column(m[j]); // image of the input axis j
        const glm::vec3 a = column * box.min[j];
        const glm::vec3 b = column * box.max[j];
        lo += glm::min(a, b);
        hi += glm::max(a, b);
    }
    return Aabb{lo, hi};
}

} // namespace nacre::math
