#pragma once
// View frustum as six planes, extracted from a view-projection matrix (Gribb & Hartmann 2001,
// "Fast Extraction of Viewing Frustum Planes from the World-View-Projection Matrix"), for the
// renderer's clip space: -w <= x <= w, -w <= y <= w, 0 <= z <= w (glClipControl GL_ZERO_TO_ONE).

#include "math/Aabb.h"

#include <array>
#include <glm/glm.hpp>

namespace nacre::math {

// Points p with dot(normal, p) + d >= 0 are on the inner side. normal has unit length, so the value
// is the signed distance — except for a plane at infinity (below), whose normal is zero.
struct Plane {
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    float d = 0.0f;
    float signedDistance(const glm::vec3& p) const { return glm::dot(normal, p) + d; }
};

enum class Containment { Outside, Intersecting, Inside };

struct Frustum {
    enum Side { Left, Right, Bottom, Top, Near, Far, SideCount };
    std::array<Plane, SideCount> planes;

    bool contains(const glm::vec3& point) const;
    // Conservative: Outside is exact (the box is fully behind one plane); a box outside the frustum
    // but not behind any single plane (near a frustum edge) reports Intersecting, as is usual for
    // the plane test (Akenine-Moller et al., Real-Time Rendering 4th ed., §22.14).
    Containment classify(const Aabb& box) const;
};

// Below this length, an extracted plane's normal is taken to be zero: the plane lies at infinity.
// With reversed-Z and an infinite far plane, row 2 of the projection is (0, 0, 0, n), so the far
// plane is "0 * p + n >= 0" — everything is inside. It is stored as normal 0, d = 1.
inline constexpr float MIN_PLANE_NORMAL_LENGTH = 1e-20f;

// Planes of the frustum of `viewProjection` (world -> clip), in world space, normalized, facing in.
// With reversed-Z the near plane is z_clip <= w_clip and the far plane z_clip >= 0.
Frustum frustumFromViewProjection(const glm::mat4& viewProjection);

// Classify the box against one plane, with the box's center c and half extent e:
// r = dot(e, |n|) is the box's extent along n; the box is Outside when s + r < 0, Inside when
// s - r >= 0 (s = signed distance of c).
Containment classify(const Plane& plane, const Aabb& box);

} // namespace nacre::math
