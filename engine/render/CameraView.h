#pragma once
// The camera a frame is seen through: a glTF camera node, or one that frames the scene's bounds.
// The eye is kept in double; everything the GPU sees is relative to it.

#include "scene/Scene.h"

#include <glm/glm.hpp>
#include <optional>

namespace nacre::render {

struct CameraView {
    glm::dvec3 eye{0.0};
    glm::dmat3 worldFromCamera{1.0}; // columns: right (+X), up (+Y), back (+Z); the view looks down -Z
    glm::mat4 projection{1.0};       // reversed-Z (depth 1 at near, 0 at far), glClipControl ZERO_TO_ONE
    bool orthographic = false;
    float znear = 0.01f;
    std::optional<float> zfar;

    glm::vec3 forward() const { return glm::vec3(-worldFromCamera[2]); }
    // Camera-relative world -> clip: rotation and projection only (the translation is the eye).
    glm::mat4 viewProjection() const;
};

// glTF camera `index` (in the flattened scene's traversal order). The image's aspect ratio is always
// used (glTF 2.0 §3.10.2 allows letterboxing or stretching when aspectRatio differs; Nacre keeps yfov
// for perspective and ymag for orthographic, and never distorts). Throws std::out_of_range.
CameraView cameraFromScene(const scene::Scene& scene, const scene::FlatScene& flat, int index, float aspect);

// A perspective camera looking down -Z at the bounds' center, far enough that the bounding sphere
// fits both the vertical and horizontal field of view.
CameraView cameraFramingBounds(const glm::dvec3& boundsMin, const glm::dvec3& boundsMax, float aspect);

// A world transform made relative to the eye (its translation minus the eye, in double), then cast to
// float: how every model, skin and instance matrix reaches the GPU (docs/numerics.md).
glm::mat4 cameraRelative(const glm::dmat4& world, const glm::dvec3& eye);

// The view turned by `degrees` about the vertical (+Y) axis through `center`: eye and orientation
// alike (a turntable; counter-clockwise seen from above).
CameraView orbitCamera(const CameraView& view, const glm::dvec3& center, double degrees);

// A camera at a pose given from outside the scene (the Python module): `cameraToWorld` in glTF's and
// OpenGL's axes (+X right, +Y up, looking down -Z; scale is orthonormalized away as for camera nodes),
// with its projection and near plane (far absent: infinite).
CameraView cameraFromPose(const glm::dmat4& cameraToWorld, const glm::mat4& projection, float znear,
                          std::optional<float> zfar);

// A camera from OpenCV's conventions: `worldToCamera` the extrinsics [R | t] (x right, y down, z
// forward, as solvePnP gives them) and the intrinsics of a width x height image
// (math::perspectiveFromIntrinsics). Throws std::invalid_argument for a singular pose or focal
// lengths that are not positive and finite.
CameraView cameraFromOpenCv(const glm::dmat4& worldToCamera, double fx, double fy, double cx, double cy,
                            int width, int height, float znear, std::optional<float> zfar);

// A near plane for a camera at `eye` that sees the bounds: just in front of them, never closer than
// 1e-3 of the distance to their center (reversed-Z float depth keeps its precision), as the framing
// camera's; inside the bounds, 1e-3 of their radius.
float nearPlaneFor(const glm::dvec3& eye, const glm::dvec3& boundsMin, const glm::dvec3& boundsMax);

// The default when the scene has a camera: its first; otherwise the framing camera.
CameraView defaultCamera(const scene::Scene& scene, const scene::FlatScene& flat, float aspect);

} // namespace nacre::render
