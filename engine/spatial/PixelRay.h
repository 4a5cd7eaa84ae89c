#pragma once
// The world-space ray under a pixel, from the camera a frame is rendered with (render::CameraView's
// fields: eye, worldFromCamera, projection, orthographic), for picking in the viewer and in
// nacre-shot --pick.

#include "spatial/ObjectBvh.h"

#include <glm/glm.hpp>

namespace nacre::spatial {

// Pixel (x, y) of a width x height image, y down from the top row, through the pixel's center
// ((x + 0.5, y + 0.5); fractional x, y pick inside a pixel). The ray spans what the frame draws:
// perspective: from the eye, t from the near plane to the far plane (infinity for an infinite far
// plane); orthographic: from the near plane's point, along the view direction, to the far plane.
// `projection` is the reversed-Z projection the frame uses (depth 1 at near, 0 at far).
Ray pixelRay(const glm::dvec3& eye, const glm::dmat3& worldFromCamera, const glm::mat4& projection,
             bool orthographic, int width, int height, double x, double y);

} // namespace nacre::spatial
