#include "render/PostAaPass.h"

#include "render/Bindings.h"

namespace nacre::render {

void PostAaPass::run(const FrameContext& frame) {
    frame.beginPass("fxaa", frame.targets().postDisplayFramebuffer());
    const gl::Program& fxaa =
        frame.program("fxaa", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "fxaa.frag"}}, {});
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), frame.targets().display.name());
    glUseProgram(fxaa.name());
    PipelineState state;
    state.framebufferSrgb = true; // the post target's store applies the sRGB curve, as the display's does
    frame.resources.state.apply(state);
    frame.drawFullScreen();
    frame.resources.state.apply(PipelineState{});
    frame.endPass();
}

} // namespace nacre::render
