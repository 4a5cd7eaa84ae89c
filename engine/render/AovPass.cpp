#include "render/AovPass.h"

namespace nacre::render {

void AovPass::run(const FrameContext& frame) {
    const CameraView& view = frame.view;
    frame.beginPass("aov", frame.targets().aovFramebuffer());
    const gl::Program& resolve =
        frame.program("aov", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "aov.frag"}},
                      frame.plan.aovDefines);
    resolve.set("uChannel", static_cast<int>(frame.settings.aov));
    resolve.set("uEyeWorld", glm::vec3(view.eye));
    resolve.set("uViewForward", view.forward());
    setPositionReconstruction(resolve, view, frame.settings.width, frame.settings.height);
    bindGBufferInputs(frame.gbuffer(), frame.gbuffer().depth.name(), false, true);
    glUseProgram(resolve.name());
    frame.drawFullScreen();
    frame.endPass();
}

} // namespace nacre::render
