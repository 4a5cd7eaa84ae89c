#pragma once
// The forward path (FrameSettings::path = RenderPath::Forward): one pass over the visible geometry in
// the G-buffer pass's draw order and depth test, each fragment shaded at once by gbuffer.frag with
// FORWARD (forward_shading.glsl: the same material code, light loop, environment term and display
// transform as the deferred path). Every light is evaluated at every shaded fragment, overdraw
// included: this is the baseline the deferred path's cost is measured against (nacre-bench,
// docs/lights.md). With an environment background, BackgroundPass then draws it.

#include "render/FramePass.h"

namespace nacre::render {

class ForwardPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
