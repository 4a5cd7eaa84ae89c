#pragma once
// The forward path's environment background (env_background.frag): fullscreen.vert's triangle lies at
// depth 0, the reversed-Z clear value, so with GL_EQUAL it covers exactly the pixels no surface was
// drawn on. (The deferred lighting pass draws the background itself, where the depth says none.)

#include "render/FramePass.h"

namespace nacre::render {

class BackgroundPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
