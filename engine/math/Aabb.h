#pragma once
// Axis-aligned bounding box.

#include <glm/glm.hpp>
#include <limits>

namespace nacre::math {

struct Aabb {
    // The empty box: min = +max_float, max = -max_float, so that expanding it by any point gives that
    // point (finite sentinels rather than infinities, which would turn into NaN in Arvo's products).
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};

    static Aabb fromMinMax(const glm::vec3& lo, const glm::vec3& hi) { return Aabb{lo, hi}; }

    bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void expand(const glm::vec3& point);
    void expand(const Aabb& other);
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 halfExtent() const { return 0.5f * (max - min); }
    bool contains(const glm::vec3& point) const;
};

// The smallest box holding the transform of every point of `box` by the AFFINE matrix `m`
// (Arvo 1990, "Transforming Axis-Aligned Bounding Boxes", Graphics Gems I): for each output axis i,
// each input axis j adds min/max of m[j][i] * box.min[j] and m[j][i] * box.max[j]. Exact for the
// transformed box, hence conservative for the transformed contents. An empty box stays empty. A
// projective matrix (last row not (0, 0, 0, 1)) is outside the method: transform the 8 corners and
// divide by w instead.
Aabb transformAabb(const Aabb& box, const glm::mat4& m);

} // namespace nacre::math
