#include "render/PostAaPass.h"

#include "render/Bindings.h"

namespace nacre::render {

void PostAaPass::run(const FrameContext& frame) {
    const FrameTargets& targets = frame.targets();
    const int width = frame.gbuffer().width(), height = frame.gbuffer().height();

    // 0. The luma image; the display image copied to the post target (the pixels FXAA leaves alone).
    frame.beginPass("fxaa_luma", targets.postLumaFramebuffer());
    frame.resources.state.apply(PipelineState{});
    glBlitNamedFramebuffer(targets.displayFramebuffer(false), targets.postDisplayFramebuffer(), 0, 0, width,
                           height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    const gl::Program& luma = frame.program(
        "fxaa_luma", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "fxaa_luma.frag"}}, {});
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), targets.display.name());
    glUseProgram(luma.name());
    frame.drawFullScreen();
    frame.endPass();

    // 1. The edge mask, as the post target's depth: 1 at edge pixels.
    frame.beginPass("fxaa_edges", targets.postDisplayFramebuffer());
    const GLfloat noEdge = 0.0f;
    glClearNamedFramebufferfv(targets.postDisplayFramebuffer(), GL_DEPTH, 0, &noEdge);
    const gl::Program& edges = frame.program(
        "fxaa_edges", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "fxaa_edges.frag"}}, {});
    glBindTextureUnit(unit(shading::FXAA_LUMA_UNIT), targets.postLuma.name());
    glUseProgram(edges.name());
    PipelineState mask;
    mask.depthTest = true;
    mask.depthFunc = GL_ALWAYS;
    mask.colorWrite = false;
    frame.resources.state.apply(mask);
    frame.drawFullScreen();
    frame.endPass();

    // 2. The filter, at the masked pixels: the full-screen triangle's depth (0.5) is less than the
    // mask's 1 only there, and the early depth test drops the rest before they are shaded.
    frame.beginPass("fxaa", targets.postDisplayFramebuffer());
    const gl::Program& fxaa =
        frame.program("fxaa", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "fxaa.frag"}}, {});
    glUseProgram(fxaa.name());
    PipelineState filter;
    filter.depthTest = true;
    filter.depthFunc = GL_LESS;
    filter.depthWrite = false;
    filter.framebufferSrgb = true; // the post target's store applies the sRGB curve, as the display's does
    frame.resources.state.apply(filter);
    frame.drawFullScreen();
    frame.resources.state.apply(PipelineState{});
    frame.endPass();
}

} // namespace nacre::render
