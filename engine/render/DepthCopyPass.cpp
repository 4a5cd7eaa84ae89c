#include "render/DepthCopyPass.h"

#include "render/Bindings.h"

namespace nacre::render {

void DepthCopyPass::run(const FrameContext& frame) {
    frame.beginPass("depth_copy", frame.targets().depthCopyFramebuffer());
    const gl::Program& copy = frame.program(
        "depth_copy", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "depth_copy.frag"}}, {});
    glBindTextureUnit(GBUFFER_DEPTH, frame.gbuffer().depth.name());
    glUseProgram(copy.name());
    frame.drawFullScreen();
    frame.endPass();
}

} // namespace nacre::render
