#include "math/Frustum.h"

namespace nacre::math {

namespace {

glm::vec4 row(const glm::mat4& m, int i) {
    return {m[0][i], m[1][i], m[2][i], m[3][i]};
}

Plane normalizedPlane(const glm::vec4& coefficients) {
    const glm::vec3 normal(coefficients);
    const float length = glm::length(normal);
    if (!(length > MIN_PLANE_NORMAL_LENGTH)) return Plane{glm::vec3(0.0f), 1.0f};
    return Plane{normal / length, coefficients.w / length};
}

} // namespace

Frustum frustumFromViewProjection(const glm::mat4& viewProjection) {
    const glm::vec4 x = row(viewProjection, 0);
    const glm::vec4 y = row(viewProjection, 1);
    const glm::vec4 z = row(viewProjection, 2);
    const glm::vec4 w = row(viewProjection, 3);
    Frustum frustum;
    frustum.planes[Frustum::Left] = normalizedPlane(w + x);   // x >= -w
    frustum.planes[Frustum::Right] = normalizedPlane(w - x);  // x <= w
    frustum.planes[Frustum::Bottom] = normalizedPlane(w + y); // y >= -w
    frustum.planes[Frustum::Top] = normalizedPlane(w - y);    // y <= w
    frustum.planes[Frustum::Near] = normalizedPlane(w - z);   // z <= w (depth 1 is near)
    frustum.planes[Frustum::Far] = normalizedPlane(z);        // z >= 0 (depth 0 is far)
    return frustum;
}

Containment classify(const Plane& plane, const Aabb& box) {
    if (box.isEmpty()) return Containment::Outside;
    const float s = plane.signedDistance(box.center());
    const float r = glm::dot(box.halfExtent(), glm::abs(plane.normal));
    if (s + r < 0.0f) return Containment::Outside;
    if (s - r >= 0.0f) return Containment::Inside;
    return Containment::Intersecting;
}

bool Frustum::contains(const glm::vec3& point) const {
    for (const Plane& plane : planes) {
        if (plane.signedDistance(point) < 0.0f) return false;
    }
    return true;
}

Containment Frustum::classify(const Aabb& box) const {
    Containment result = Containment::Inside;
    for (const Plane& plane : planes) {
        const Containment c = math::classify(plane, box);
        if (c == Containment::Outside) return Containment::Outside;
        if (c == Containment::Intersecting) result = Containment::Intersecting;
    }
    return result;
}

} // namespace nacre::math
