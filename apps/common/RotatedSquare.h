#pragma once
// The exact-coverage reference of docs/antialiasing.md: assets/antialiasing/rotated-square.gltf's
// square, its corners projected to the image in double, for math::convexPolygonCoverage. Used by
// nacre-bench's aa_edges table and the anti-aliasing GL tests.

#include "common/SceneLoading.h"
#include "render/CameraView.h"

#include <glm/glm.hpp>
#include <vector>

namespace nacre::app {

// The square's corners (the asset lists them in order) in image coordinates of a width x height frame
// seen through `view`; the square is the scene's first mesh instance.
std::vector<glm::dvec2> rotatedSquareInImage(const LoadedScene& square, const render::CameraView& view,
                                             int width, int height);

} // namespace nacre::app
