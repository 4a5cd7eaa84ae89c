#include "render/AovPass.h"

namespace nacre::render {

void AovPass::run(const FrameContext& frame) {
    const CameraView& view = frame.view;
    const GLuint framebuffer = frame.targets().aovFramebuffer();
    frame.beginPass("aov", framebuffer);
    clearBackground(framebuffer, false, false); // the background's channels are 0
    const gl::Program& resolve =
        frame.program("aov", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "aov.frag"}},
                      frame.plan.aovDefines);
    resolve.set("uChannel", static_cast<int>(frame.settings.aov));
    resolve.set("uEyeWorld", glm::vec3(view.eye));
    resolve.set("uViewForward", view.forward());
    setPositionReconstruction(resolve, view, frame.settings.width, frame.settings.height);
    bindGBufferInputs(frame.gbuffer(), false, true);
    glUseProgram(resolve.name());
    frame.resources.state.apply(coveredPixelsOnly());
    frame.drawFullScreen();
    frame.resources.state.apply(PipelineState{});
    frame.endPass();
}

} // namespace nacre::render
