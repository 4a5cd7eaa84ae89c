#include "render/CameraView.h"

#include "math/Projection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nacre::render {
namespace {

// A camera node's matrix may carry scale (glTF forbids it only for skinned meshes); the view frame
// is its orthonormalized rotation.
glm::dmat3 orthonormalRotation(const glm::dmat4& world) {
    glm::dvec3 back = glm::dvec3(world[2]);
    glm::dvec3 up = glm::dvec3(world[1]);
    back = glm::length(back) > 0.0 ? glm::normalize(back) : glm::dvec3(0, 0, 1);
    glm::dvec3 right = glm::cross(up, back);
    if (glm::length(right) < 1e-12) right = glm::dvec3(world[0]);
    right = glm::normalize(right);
    up = glm::cross(back, right);
    return glm::dmat3(right, up, back);
}

} // namespace

glm::mat4 CameraView::viewProjection() const {
    const glm::mat3 cameraFromWorld = glm::mat3(glm::transpose(worldFromCamera));
    return projection * glm::mat4(cameraFromWorld);
}

CameraView cameraFromScene(const scene::Scene& scene, const scene::FlatScene& flat, int index, float aspect) {
    if (index < 0 || index >= static_cast<int>(flat.cameras.size()))
        throw std::out_of_range("camera " + std::to_string(index) + " does not exist: scene " +
                                std::to_string(flat.sceneIndex) + " has " +
                                std::to_string(flat.cameras.size()) + " camera(s)");
    const auto& instance = flat.cameras[static_cast<std::size_t>(index)];
    const auto& camera = scene.cameras.at(static_cast<std::size_t>(instance.camera));
    CameraView view;
    view.eye = glm::dvec3(instance.world[3]);
    view.worldFromCamera = orthonormalRotation(instance.world);
    view.znear = camera.znear;
    view.zfar = camera.zfar;
    if (camera.type == scene::Camera::Type::Perspective) {
        view.projection = math::perspectiveReversedZ(camera.yfov, aspect, camera.znear, camera.zfar);
    } else {
        view.orthographic = true;
        const float far = camera.zfar.value_or(camera.znear + 1000.0f);
        view.projection = math::orthographicReversedZ(camera.ymag * aspect, camera.ymag, camera.znear, far);
    }
    return view;
}

CameraView cameraFramingBounds(const glm::dvec3& boundsMin, const glm::dvec3& boundsMax, float aspect) {
    const bool empty = boundsMin.x > boundsMax.x;
    const glm::dvec3 center = empty ? glm::dvec3(0.0) : 0.5 * (boundsMin + boundsMax);
    // A point-sized scene still gets a camera at a finite distance.
    constexpr double MIN_FRAMING_EXTENT = 1e-6;
    const glm::dvec3 half =
        empty ? glm::dvec3(1.0) : glm::max(0.5 * (boundsMax - boundsMin), glm::dvec3(MIN_FRAMING_EXTENT));
    constexpr float FRAMING_YFOV = 0.7853981633974483f; // 45 degrees, the Sample Viewer's default
    // Fit the box's front face in both fields of view, as the glTF Sample Viewer's fitViewToScene does,
    // with a margin so that the silhouette does not touch the image border.
    constexpr double FRAMING_MARGIN = 1.1;
    const double tanHalfY = std::tan(FRAMING_YFOV / 2.0);
    const double tanHalfX = tanHalfY * aspect;
    const double fit = std::max(half.x / tanHalfX, half.y / tanHalfY) * FRAMING_MARGIN;
    const double distance = half.z + fit;
    CameraView view;
    view.eye = center + glm::dvec3(0.0, 0.0, distance);
    view.worldFromCamera = glm::dmat3(1.0);
    // Near plane just in front of the bounds, and never closer than a small fraction of the distance
    // so that reversed-Z float depth keeps its precision (docs/pipeline.md).
    const double radius = glm::length(half);
    view.znear = static_cast<float>(std::max(distance - radius, distance * 1e-3) * 0.9);
    view.projection = math::perspectiveReversedZ(FRAMING_YFOV, aspect, view.znear, std::nullopt);
    return view;
}

glm::mat4 cameraRelative(const glm::dmat4& world, const glm::dvec3& eye) {
    glm::dmat4 relative = world;
    relative[3] = glm::dvec4(glm::dvec3(world[3]) - eye, 1.0);
    return glm::mat4(relative);
}

CameraView orbitCamera(const CameraView& view, const glm::dvec3& center, double degrees) {
    const double angle = glm::radians(degrees);
    const double c = std::cos(angle), s = std::sin(angle);
    // Rotation about +Y, right-handed: x' = c x + s z, z' = -s x + c z.
    const glm::dmat3 turn(glm::dvec3(c, 0.0, -s), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(s, 0.0, c));
    CameraView turned = view;
    turned.eye = center + turn * (view.eye - center);
    turned.worldFromCamera = turn * view.worldFromCamera;
    return turned;
}

CameraView cameraFromPose(const glm::dmat4& cameraToWorld, const glm::mat4& projection, float znear,
                          std::optional<float> zfar) {
    CameraView view;
    view.eye = glm::dvec3(cameraToWorld[3]);
    view.worldFromCamera = orthonormalRotation(cameraToWorld);
    view.projection = projection;
    view.znear = znear;
    view.zfar = zfar;
    return view;
}

CameraView cameraFromOpenCv(const glm::dmat4& worldToCamera, double fx, double fy, double cx, double cy,
                            int width, int height, float znear, std::optional<float> zfar) {
    if (!(fx > 0.0 && fy > 0.0 && std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) &&
          std::isfinite(cy)))
        throw std::invalid_argument("intrinsics: fx and fy must be positive, and fx, fy, cx, cy finite");
    const double determinant = glm::determinant(glm::dmat3(worldToCamera));
    if (!(std::abs(determinant) > 1e-12) || !std::isfinite(determinant))
        throw std::invalid_argument("the OpenCV pose's rotation is singular");
    // OpenCV's camera axes are OpenGL's with y and z negated: camera-to-world(GL) =
    // inverse(worldToCamera) * diag(1, -1, -1, 1).
    const glm::dmat4 flip(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, -1, 0),
                          glm::dvec4(0, 0, 0, 1));
    return cameraFromPose(glm::inverse(worldToCamera) * flip,
                          math::perspectiveFromIntrinsics(fx, fy, cx, cy, width, height, znear, zfar), znear,
                          zfar);
}

float nearPlaneFor(const glm::dvec3& eye, const glm::dvec3& boundsMin, const glm::dvec3& boundsMax) {
    if (boundsMin.x > boundsMax.x) return 0.01f; // no bounds: the glTF examples' usual near plane
    const glm::dvec3 center = 0.5 * (boundsMin + boundsMax);
    const double radius = std::max(glm::length(0.5 * (boundsMax - boundsMin)), 1e-6);
    const double distance = glm::length(eye - center);
    const double near =
        distance > radius ? std::max(distance - radius, distance * 1e-3) * 0.9 : radius * 1e-3;
    return static_cast<float>(near);
}

CameraView defaultCamera(const scene::Scene& scene, const scene::FlatScene& flat, float aspect) {
    if (!flat.cameras.empty()) return cameraFromScene(scene, flat, 0, aspect);
    return cameraFramingBounds(flat.boundsMin, flat.boundsMax, aspect);
}

} // namespace nacre::render
