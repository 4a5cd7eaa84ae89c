#pragma once
// Post-process anti-aliasing of a finished display frame (FrameSettings::postAa): FXAA (fxaa.frag) reads
// the display target through its sRGB texture and writes the post target, which the frame is then read
// back and shown from. docs/antialiasing.md measures it against supersampling.

#include "render/FramePass.h"

namespace nacre::render {

class PostAaPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
