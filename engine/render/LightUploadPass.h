#pragma once
// The frame's lights, with their radii of influence, into the light texels (FrameResources::lights)
// that the lighting loop, the cull pass and the forward path read through LIGHT_TEXELS_UNIT. With
// light volumes only the full-screen lights go there; LightVolumesPass uploads its own. Untimed: a
// buffer update, no draw.

#include "render/FramePass.h"

namespace nacre::render {

class LightUploadPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
