#include "math/LookAt.h"

#include <cmath>

namespace nacre::math {

namespace {

// The world axis with the smallest |component| of the direction: the one furthest from parallel.
glm::vec3 leastAlignedAxis(const glm::vec3& direction) {
    const glm::vec3 a = glm::abs(direction);
    if (a.x <= a.y && a.x <= a.z) return {1.0f, 0.0f, 0.0f};
    if (a.y <= a.z) return {0.0f, 1.0f, 0.0f};
    return {0.0f, 0.0f, 1.0f};
}

} // namespace

glm::mat4 lookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    glm::vec3 forward = target - eye;
    const float forwardLength = glm::length(forward);
    forward = forwardLength > 0.0f ? forward / forwardLength : glm::vec3(0.0f, 0.0f, -1.0f);

    glm::vec3 side = glm::cross(forward, up);
    const float upLength = glm::length(up);
    if (!(glm::length(side) > MIN_LOOK_AT_SINE * upLength)) {
        side = glm::cross(forward, leastAlignedAxis(forward));
    }
    side = glm::normalize(side);
    const glm::vec3 trueUp = glm::cross(side, forward);

    // Rows of the rotation are the camera axes (side, up, -forward); then translate by -eye.
    glm::mat4 view(1.0f);
    view[0][0] = side.x;
    view[1][0] = side.y;
    view[2][0] = side.z;
    view[0][1] = trueUp.x;
    view[1][1] = trueUp.y;
    view[2][1] = trueUp.z;
    view[0][2] = -forward.x;
    view[1][2] = -forward.y;
    view[2][2] = -forward.z;
    view[3][0] = -glm::dot(side, eye);
    view[3][1] = -glm::dot(trueUp, eye);
    view[3][2] = glm::dot(forward, eye);
    return view;
}

} // namespace nacre::math
