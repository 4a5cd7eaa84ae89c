#include "math/Projection.h"

#include <cmath>

namespace nacre::math {

glm::mat4 perspectiveCourse(float fovY, float aspect, float n, float f) {
    const float t = std::tan(fovY * 0.5f);
    glm::mat4 m(0.0f);
    m[0][0] = 1.0f / (aspect * t);
    m[1][1] = 1.0f / t;
    m[2][2] = -(f + n) / (f - n);
    m[3][2] = -2.0f * f * n / (f - n); // row 2, column 3 (see the note on the slide's typo)
    m[2][3] = -1.0f;                   // row 3, column 2: w' = -z
    return m;
}

glm::mat4 orthographicCourse(float left, float right, float bottom, float top, float n, float f) {
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / (right - left);
    m[1][1] = 2.0f / (top - bottom);
    m[2][2] = -2.0f / (f - n);
    m[3][0] = -(right + left) / (right - left);
    m[3][1] = -(top + bottom) / (top - bottom);
    m[3][2] = -(f + n) / (f - n);
    return m;
}

glm::mat4 perspectiveReversedZ(float fovY, float aspect, float near, std::optional<float> far) {
    const float t = std::tan(fovY * 0.5f);
    glm::mat4 m(0.0f);
    m[0][0] = 1.0f / (aspect * t);
    m[1][1] = 1.0f / t;
    m[2][3] = -1.0f; // w' = -z = d
    if (far) {
        const float f = *far;
        m[2][2] = near / (f - near);
        m[3][2] = near * f / (f - near);
    } else {
        m[2][2] = 0.0f; // lim n / (f - n) as f -> inf
        m[3][2] = near; // lim n f / (f - n) as f -> inf
    }
    return m;
}

glm::mat4 perspectiveFromIntrinsics(double fx, double fy, double cx, double cy, int width, int height,
                                    float near, std::optional<float> far) {
    glm::mat4 m = perspectiveReversedZ(1.0f, 1.0f, near, far); // its depth rows; x and y below
    const double w = static_cast<double>(width), h = static_cast<double>(height);
    m[0][0] = static_cast<float>(2.0 * fx / w);
    m[1][1] = static_cast<float>(2.0 * fy / h);
    m[2][0] = static_cast<float>(1.0 - 2.0 * (cx + 0.5) / w);
    m[2][1] = static_cast<float>(2.0 * (cy + 0.5) / h - 1.0);
    return m;
}

glm::mat4 orthographicReversedZ(float xmag, float ymag, float near, float far) {
    glm::mat4 m(1.0f);
    m[0][0] = 1.0f / xmag;
    m[1][1] = 1.0f / ymag;
    m[2][2] = 1.0f / (far - near); // z = -near -> 1, z = -far -> 0
    m[3][2] = far / (far - near);
    return m;
}

} // namespace nacre::math
