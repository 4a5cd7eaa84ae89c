#include "math/DoubleTransform.h"

namespace nacre::math {

glm::dmat4 composeTrs(const glm::dvec3& translation, const glm::dquat& rotation, const glm::dvec3& scale) {
    const double length = glm::length(rotation);
    const glm::dquat unit = length > 0.0 ? rotation / length : glm::dquat(1.0, 0.0, 0.0, 0.0);
    const glm::dmat3 r = glm::mat3_cast(unit);
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(r[0] * scale.x, 0.0);
    m[1] = glm::dvec4(r[1] * scale.y, 0.0);
    m[2] = glm::dvec4(r[2] * scale.z, 0.0);
    m[3] = glm::dvec4(translation, 1.0);
    return m;
}

} // namespace nacre::math
