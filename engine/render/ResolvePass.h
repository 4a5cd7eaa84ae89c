#pragma once
// The display transform of the accumulated radiance (display_resolve.frag: exposure, tone mapping,
// sRGB into the 8-bit display target), for a PNG of a frame whose lighting wrote radiance (the light
// volumes add into it).

#include "render/FramePass.h"

namespace nacre::render {

class ResolvePass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
