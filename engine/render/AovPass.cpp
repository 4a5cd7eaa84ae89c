#include "render/AovPass.h"

namespace nacre::render {

void AovPass::run(const FrameContext& frame) {
    const CameraView& view = frame.view;
    const GLuint framebuffer = frame.targets().aovFramebuffer();
    frame.beginPass("aov", framebuffer);
    // The background's channels are 0, or -1 for the ids (no node, no material), alpha 0.
    if (readsIds(frame.settings.aov)) {
        const float noId[4] = {-1.0f, -1.0f, -1.0f, 0.0f};
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, noId);
    } else {
        clearBackground(framebuffer, false, false);
    }
    // One program per channel (AOV_CHANNEL): the compiler drops every decode the channel does not
    // read (the depth's program: 1.0 of 2.8 ms at 640x480 on llvmpipe, docs/python.md).
    std::vector<gl::ShaderDefine> defines = frame.plan.aovDefines;
    defines.push_back({"AOV_CHANNEL", std::to_string(static_cast<int>(frame.settings.aov))});
    const gl::Program& resolve = frame.program(
        "aov", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "aov.frag"}}, defines);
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
