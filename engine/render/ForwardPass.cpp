#include "render/ForwardPass.h"

#include "render/GeometryPass.h"

namespace nacre::render {

void ForwardPass::run(const FrameContext& frame) {
    const FramePlan& plan = frame.plan;
    const bool toDisplay = plan.output == Output::Display;
    const GLuint framebuffer = toDisplay ? frame.targets().displayFramebuffer(plan.keepRadiance)
                                         : frame.targets().radianceFramebuffer();
    frame.beginPass("forward", framebuffer);
    clearBackground(framebuffer, toDisplay, plan.keepRadiance);
    const float farDepth = 0.0f;
    glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &farDepth);
    if (frame.environment) bindEnvironmentResources(*frame.environment); // once: the draws set their uniforms
    bindLayerResources(frame.scene);
    const ForwardDraw forward{plan.forwardDefines, toDisplay};
    drawGeometry(frame, &forward);
    frame.endPass();
}

} // namespace nacre::render
