#include "render/ResolvePass.h"

#include "render/Bindings.h"

namespace nacre::render {

void ResolvePass::run(const FrameContext& frame) {
    frame.beginPass("resolve", frame.targets().displayFramebuffer(false));
    const gl::Program& resolve =
        frame.program("display_resolve",
                      {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "display_resolve.frag"}},
                      frame.plan.resolveDefines);
    resolve.set("uExposureEv", frame.settings.exposureEv);
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), frame.targets().radiance.name());
    glUseProgram(resolve.name());
    PipelineState state;
    state.framebufferSrgb = true; // the display target's store applies the sRGB curve
    frame.resources.state.apply(state);
    frame.drawFullScreen();
    frame.resources.state.apply(PipelineState{});
    frame.endPass();
}

} // namespace nacre::render
