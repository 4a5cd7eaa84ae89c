#pragma once
// Tiled light culling (light_cull.comp, docs/lights.md): the lights are binned to screen tiles on the
// CPU by their projected spheres of influence, then a compute pass tests each tile's candidates
// against the tile's depth bounds and writes the tile's light list (FrameResources::tiles) for the
// lighting pass. After the frame, collect() turns the tiles' statistics into FrameStats' lights per
// pixel.

#include "render/FramePass.h"

namespace nacre::render {

class LightCullPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
    // After glFinish: the lights evaluated per covered pixel (mean, max), and the overflowed tiles.
    static void collect(TileLists& tiles, FrameStats& stats);

  private:
    gl::Buffer binBuffer_;     // binLightsToTiles's candidates, for light_cull.comp
    gl::Buffer sphereBuffer_;  // per light: centre, radius of influence (< 0: directional)
    gl::Texture sphereTexels_; // sphereBuffer_ as RGBA32UI texels of float bits (LIGHT_SPHERES_UNIT)
};

} // namespace nacre::render
