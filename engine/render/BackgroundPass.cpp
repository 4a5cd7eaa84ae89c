#include "render/BackgroundPass.h"

namespace nacre::render {

void BackgroundPass::run(const FrameContext& frame) {
    const FramePlan& plan = frame.plan;
    const CameraView& view = frame.view;
    const bool toDisplay = plan.output == Output::Display;
    // The forward pass's framebuffer stays bound: changing it would lose the timer query's start.
    frame.resources.timer.begin("background");
    const gl::Program& background =
        frame.program("env_background",
                      {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "env_background.frag"}},
                      plan.backgroundDefines);
    setEnvironmentUniforms(background, *frame.environment, view);
    background.set("uOrthographic", view.orthographic ? 1 : 0);
    background.set("uViewForward", view.forward());
    background.set("uImageSize", glm::vec2(frame.settings.width, frame.settings.height));
    if (toDisplay) background.set("uExposureEv", frame.settings.exposureEv);
    glUseProgram(background.name());
    PipelineState state;
    state.depthTest = true;
    state.depthFunc = GL_EQUAL;
    state.depthWrite = false;
    state.framebufferSrgb = true;
    if (plan.sumsSamples) addToSampleSum(state); // into the lighting pass's sample sum
    frame.resources.state.apply(state);
    frame.drawFullScreen();
    frame.resources.state.apply(PipelineState{});
    frame.endPass();
}

} // namespace nacre::render
