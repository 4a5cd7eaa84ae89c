#pragma once
// An R32F copy of the G-buffer's depth (depth_copy.frag), for the light volumes' shaders to read:
// their framebuffer tests against the depth-stencil texture and writes its stencil, so they cannot
// sample it.

#include "render/FramePass.h"

namespace nacre::render {

class DepthCopyPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
