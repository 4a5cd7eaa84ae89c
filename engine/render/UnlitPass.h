#pragma once
// glTF lines and points without normals, drawn unlit (their base color as it is: glTF 2.0 §3.7.2.1
// leaves them no normal to light with) over the lit frame by gbuffer.frag with FORWARD and UNLIT,
// depth-tested against the frame's depth without writing it, into the display (display transform
// applied as the lighting pass applies it) or the radiance. Planned only for a scene that has such
// primitives (SceneFeatures::unlitPrimitives); AOV frames leave them out (they are not in the G-buffer).

#include "render/FramePass.h"

namespace nacre::render {

class UnlitPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
