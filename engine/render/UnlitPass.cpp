#include "render/UnlitPass.h"

#include "render/GeometryPass.h"

namespace nacre::render {

void UnlitPass::run(const FrameContext& frame) {
    const FramePlan& plan = frame.plan;
    const GLuint framebuffer = plan.unlitToDisplay ? frame.targets().displayFramebuffer(plan.keepRadiance)
                                                   : frame.targets().radianceFramebuffer();
    frame.beginPass("unlit", framebuffer);
    const ForwardDraw unlit{plan.unlitDefines, plan.unlitToDisplay, true};
    drawGeometry(frame, &unlit);
    frame.endPass();
}

} // namespace nacre::render
