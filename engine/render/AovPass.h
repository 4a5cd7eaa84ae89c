#pragma once
// One G-buffer channel as floats (aov.frag, nacre-shot --aov): position and normal in world space,
// albedo, roughness, metallic, depth, emission; background 0. No lighting runs.

#include "render/FramePass.h"

namespace nacre::render {

class AovPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
