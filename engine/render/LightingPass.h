#pragma once
// The lighting pass (screen_pass.vert, lighting.frag): one full-screen triangle that reads the
// G-buffer once per pixel and sums emission, every light of the pixel (all of them, or its tile's
// list) and the environment term; writes the display image (exposure, tone mapping, sRGB) or the
// linear radiance, or, for --aov light-count, the number of lights evaluated.

#include "render/FramePass.h"

namespace nacre::render {

class LightingPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
