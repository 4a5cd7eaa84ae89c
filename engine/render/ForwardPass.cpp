#include "render/ForwardPass.h"

#include "render/GeometryPass.h"

namespace nacre::render {

void ForwardPass::run(const FrameContext& frame) {
    const FramePlan& plan = frame.plan;
    const bool toDisplay = plan.output == Output::Display;
    const GLuint framebuffer = frame.targets().forwardFramebuffer(toDisplay, plan.keepRadiance);
    frame.beginPass("forward", framebuffer);
    // The background is what the shading writes there: opaque black for display, zero radiance and
    // coverage for EXR (and for the kept radiance beside the display).
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const float opaqueBlack[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, toDisplay ? opaqueBlack : zero);
    if (plan.keepRadiance) glClearNamedFramebufferfv(framebuffer, GL_COLOR, 1, zero);
    const float farDepth = 0.0f;
    glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &farDepth);
    if (frame.environment) bindEnvironmentResources(*frame.environment); // once: the draws set their uniforms
    const ForwardDraw forward{plan.forwardDefines, toDisplay};
    drawGeometry(frame, &forward);
    frame.endPass();
}

} // namespace nacre::render
