#pragma once
// Post-process anti-aliasing of a finished display frame (FrameSettings::postAa): FXAA in three
// passes, into the post target, which the frame is then read back and shown from:
//   fxaa_luma   the display image's luma into a 16-bit image; the display copied to the post target
//   fxaa_edges  the edge mask, as the post target's depth (1 where FXAA's edge test passes)
//   fxaa        the filter (fxaa.frag) at the masked pixels only, by the early depth test
// llvmpipe runs every branch of a shader for every lane of a block, so the mask, not fxaa.frag's
// early return, is what keeps the search off the pixels that are no edge (at 1280x720 on
// DamagedHelmet, 93 ms for one pass reading the sRGB display, 16 ms for the three). CPU twin:
// shading::fxaa. docs/antialiasing.md measures it against supersampling.

#include "render/FramePass.h"

namespace nacre::render {

class PostAaPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
