#include "render/VisibleSet.h"

#include "math/Frustum.h"
#include "render/PassTimer.h"

namespace nacre::render {

std::vector<const Drawable*> visibleDrawables(const GpuScene& scene, const CameraView& view,
                                              FrameStats& stats) {
    const double start = nowMs();
    // Frustum planes in camera-relative space; the object BVH drops subtrees outside a plane, accepts
    // subtrees inside all of them, and tests the objects of the others as brute force would (boxes
    // shifted by the eye in double first): the same set (docs/spatial.md). Kept in GpuScene's draw order.
    const math::Frustum frustum = math::frustumFromViewProjection(view.viewProjection());
    std::vector<std::uint32_t> indices;
    scene.objectBvh().cull(frustum, view.eye, indices);
    spatial::sortObjectIndices(indices, scene.drawables().size());
    std::vector<const Drawable*> visible;
    visible.reserve(indices.size());
    for (const std::uint32_t index : indices) visible.push_back(&scene.drawables()[index]);
    stats.objectsTotal = scene.drawables().size();
    stats.objectsVisible = visible.size();
    stats.cullMs = nowMs() - start;
    return visible;
}

} // namespace nacre::render
