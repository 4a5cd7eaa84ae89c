#pragma once
// The viewer's camera: a render::CameraView (the same type nacre-shot renders through) moved by
// orbit, pan and zoom about a target point. Starts as the camera nacre-shot would choose, unchanged,
// so that an unmoved viewer renders exactly nacre-shot's frame.

#include "render/CameraView.h"

#include <glm/glm.hpp>

namespace nacre::view {

class OrbitCamera {
  public:
    // `view` as chosen for the scene; the target is the point on the view axis nearest the scene's
    // center (or 1 unit ahead when the center is behind the eye).
    void reset(const render::CameraView& view, const glm::dvec3& sceneCenter);

    // Pixel deltas of a drag; the image height scales pan so that the point under the cursor follows it.
    void orbit(double dxPixels, double dyPixels);
    void pan(double dxPixels, double dyPixels, int imageHeight);
    void zoom(double wheelSteps); // > 0: closer
    // Keeps the orientation, moves to see the whole box (as render::cameraFramingBounds fits it).
    void frame(const glm::dvec3& boundsMin, const glm::dvec3& boundsMax, float aspect);
    void setAspect(float aspect); // keeps the vertical field of view (or ymag)
    // Fly mode: move the eye (and the target with it) along the camera's axes, in world units;
    // look turns the camera about its eye (a drag of dx, dy pixels, as orbit turns it about the target).
    void fly(double forward, double right, double up);
    void look(double dxPixels, double dyPixels);

    const render::CameraView& view() const { return view_; }
    const glm::dvec3& target() const { return target_; }
    double distance() const { return distance_; }

  private:
    void placeEye();
    void turn(double dxPixels, double dyPixels); // rotates the camera frame in place (orbit, look)
    render::CameraView view_;
    glm::dvec3 target_{0.0};
    double distance_ = 1.0;
};

} // namespace nacre::view
