#include "view/OrbitCamera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtx/rotate_vector.hpp>

namespace nacre::view {
namespace {

constexpr double ORBIT_RADIANS_PER_PIXEL = 0.01;
constexpr double ZOOM_FACTOR_PER_STEP = 0.9; // one wheel step closer: 90 % of the distance
constexpr double MIN_DISTANCE = 1e-6;
constexpr double MAX_ABS_UP_DOT_BACK = 0.995; // orbit stops short of the poles (no flip over the top)

glm::dmat3 rotation(double angle, const glm::dvec3& axis) {
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, axis));
}

glm::dmat3 orthonormalize(const glm::dmat3& m) {
    const glm::dvec3 back = glm::normalize(m[2]);
    const glm::dvec3 right = glm::normalize(glm::cross(m[1], back));
    return glm::dmat3(right, glm::cross(back, right), back);
}

} // namespace

void OrbitCamera::reset(const render::CameraView& view, const glm::dvec3& sceneCenter) {
    view_ = view;
    const glm::dvec3 forward = -view.worldFromCamera[2];
    const double along = glm::dot(sceneCenter - view.eye, forward);
    distance_ = along > MIN_DISTANCE ? along : 1.0;
    target_ = view.eye + forward * distance_;
}

void OrbitCamera::placeEye() {
    view_.eye = target_ + view_.worldFromCamera[2] * distance_;
}

// Yaw about world +Y, then pitch about the camera's right axis unless that would pass the pole.
void OrbitCamera::turn(double dxPixels, double dyPixels) {
    const glm::dvec3 up(0.0, 1.0, 0.0);
    glm::dmat3 frame = rotation(-dxPixels * ORBIT_RADIANS_PER_PIXEL, up) * view_.worldFromCamera;
    const glm::dmat3 pitched = rotation(-dyPixels * ORBIT_RADIANS_PER_PIXEL, frame[0]) * frame;
    if (std::abs(glm::dot(pitched[2], up)) < MAX_ABS_UP_DOT_BACK) frame = pitched;
    view_.worldFromCamera = orthonormalize(frame);
}

void OrbitCamera::orbit(double dxPixels, double dyPixels) {
    turn(dxPixels, dyPixels);
    placeEye();
}

void OrbitCamera::pan(double dxPixels, double dyPixels, int imageHeight) {
    // projection[1][1] is 1 / tan(yfov / 2) (perspective) or 1 / ymag (orthographic).
    const double halfHeight = 1.0 / static_cast<double>(view_.projection[1][1]);
    const double worldPerPixel =
        (view_.orthographic ? 1.0 : distance_) * 2.0 * halfHeight / std::max(imageHeight, 1);
    const glm::dvec3 move =
        (-dxPixels * view_.worldFromCamera[0] + dyPixels * view_.worldFromCamera[1]) * worldPerPixel;
    target_ += move;
    view_.eye += move;
}

void OrbitCamera::zoom(double wheelSteps) {
    const double factor = std::pow(ZOOM_FACTOR_PER_STEP, wheelSteps);
    if (view_.orthographic) { // the box seen shrinks: scale the projection
        view_.projection[0][0] /= static_cast<float>(factor);
        view_.projection[1][1] /= static_cast<float>(factor);
        return;
    }
    distance_ = std::max(distance_ * factor, MIN_DISTANCE);
    placeEye();
}

void OrbitCamera::frame(const glm::dvec3& boundsMin, const glm::dvec3& boundsMax, float aspect) {
    const render::CameraView framed = render::cameraFramingBounds(boundsMin, boundsMax, aspect);
    const bool empty = boundsMin.x > boundsMax.x;
    target_ = empty ? glm::dvec3(0.0) : 0.5 * (boundsMin + boundsMax);
    distance_ = glm::length(framed.eye - target_);
    const glm::dmat3 orientation = view_.worldFromCamera;
    view_ = framed;
    view_.worldFromCamera = orientation;
    placeEye();
}

void OrbitCamera::fly(double forward, double right, double up) {
    const glm::dvec3 move = -forward * view_.worldFromCamera[2] + right * view_.worldFromCamera[0] +
                            up * view_.worldFromCamera[1];
    view_.eye += move;
    target_ += move;
}

void OrbitCamera::look(double dxPixels, double dyPixels) {
    turn(dxPixels, dyPixels);
    target_ = view_.eye - view_.worldFromCamera[2] * distance_;
}

void OrbitCamera::setAspect(float aspect) {
    if (!(aspect > 0.0f)) return;
    view_.projection[0][0] = view_.projection[1][1] / aspect;
}

} // namespace nacre::view
