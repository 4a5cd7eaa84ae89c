#pragma once
// CPU frustum culling over the scene's object BVH (docs/spatial.md): the drawables a camera sees, in
// GpuScene's draw order (by program, then material).

#include "render/CameraView.h"
#include "render/FrameStats.h"
#include "render/GpuScene.h"

#include <vector>

namespace nacre::render {

// Fills stats.objectsTotal, objectsVisible and cullMs.
std::vector<const Drawable*> visibleDrawables(const GpuScene& scene, const CameraView& view,
                                              FrameStats& stats);

} // namespace nacre::render
