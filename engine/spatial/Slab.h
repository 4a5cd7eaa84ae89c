#pragma once
// The ray-box slab test (Kay & Kajiya 1986) both trees use, in float, padded so that a hit the
// triangle test finds on a box's surface is never missed: each bound moves out by SLAB_PADDING of the
// magnitudes in its subtraction, which covers the rounding of the ray's origin and of the box when
// they were cast to float, and the exit distance grows by 1 + 2 gamma(3) (pbrt-v3 §3.9.2, "Robust
// bounds intersections").

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace nacre::spatial {

inline constexpr float SLAB_PADDING = 1e-6f; // about 16 float ulps of the operands
inline constexpr float SLAB_EXIT_SCALE =
    1.0000004f; // 1 + 2 gamma(3), gamma(n) = n eps / (1 - n eps), eps = 2^-24
// Deepest tree: MAX_SAH_DEPTH SAH levels, then halving splits of at most 2^32 items, plus the root.
inline constexpr int BVH_STACK_SIZE = 128;

struct SlabRay {
    glm::vec3 origin;
    glm::vec3 inverseDirection;
    glm::bvec3 zero; // direction component exactly 0: the ray never leaves that slab or never enters it
};

inline SlabRay makeSlabRay(const glm::vec3& origin, const glm::vec3& direction) {
    SlabRay ray;
    ray.origin = origin;
    ray.zero = glm::equal(direction, glm::vec3(0.0f));
    ray.inverseDirection = 1.0f / direction;
    return ray;
}

// True when the ray meets [min, max] for some t in [tMin, tMax]; tEntry: where it enters.
inline bool slab(const SlabRay& ray, const glm::vec3& min, const glm::vec3& max, double tMin, double tMax,
                 float& tEntry) {
    float t0 = static_cast<float>(tMin);
    float t1 = static_cast<float>(tMax);
    for (int axis = 0; axis < 3; ++axis) {
        const float o = ray.origin[axis];
        const float pad = SLAB_PADDING * (std::abs(o) + std::max(std::abs(min[axis]), std::abs(max[axis])));
        const float lo = min[axis] - pad;
        const float hi = max[axis] + pad;
        if (ray.zero[axis]) {
            if (o < lo || o > hi) return false;
            continue;
        }
        float a = (lo - o) * ray.inverseDirection[axis];
        float b = (hi - o) * ray.inverseDirection[axis];
        if (a > b) std::swap(a, b);
        b += std::abs(b) * (SLAB_EXIT_SCALE - 1.0f);
        t0 = a > t0 ? a : t0;
        t1 = b < t1 ? b : t1;
        if (t0 > t1) return false;
    }
    tEntry = t0;
    return true;
}

} // namespace nacre::spatial
