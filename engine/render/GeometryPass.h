#pragma once
// The G-buffer pass (gbuffer.vert, gbuffer.frag): every visible primitive drawn once into the
// G-buffer, its material evaluated per pixel (docs/pipeline.md). Its draw loop is also the forward
// path's (ForwardPass.cpp), with the forward program and its frame defines.

#include "render/FramePass.h"

namespace nacre::render {

// The forward path's part of the draw loop; null: the G-buffer pass.
struct ForwardDraw {
    const std::vector<gl::ShaderDefine>& defines; // FramePlan::forwardDefines (unlitDefines)
    bool toDisplay = true;
    bool unlit = false; // UnlitPass: only the unlit lines and points, depth-tested without depth writes
};

// The visible primitives, depth-tested (reversed Z) into the bound framebuffer: the unlit ones (lines
// and points without normals) when forward->unlit, all the others otherwise.
void drawGeometry(const FrameContext& frame, const ForwardDraw* forward);

class GeometryPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

} // namespace nacre::render
