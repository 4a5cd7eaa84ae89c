#include "render/FrameTargets.h"

#include "gl/GL.h"

#include <vector>

namespace nacre::render {

gl::Framebuffer FrameTargets::colorTargets(std::initializer_list<const gl::Texture*> colors,
                                           const gl::Texture* depth, GLenum depthAttachment,
                                           const char* what) {
    gl::Framebuffer framebuffer = gl::Framebuffer::create();
    std::vector<GLenum> drawBuffers;
    for (const gl::Texture* color : colors) {
        const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(drawBuffers.size());
        glNamedFramebufferTexture(framebuffer.name(), attachment, color->name(), 0);
        drawBuffers.push_back(attachment);
    }
    if (drawBuffers.size() > 1)
        glNamedFramebufferDrawBuffers(framebuffer.name(), static_cast<GLsizei>(drawBuffers.size()),
                                      drawBuffers.data());
    if (depth) glNamedFramebufferTexture(framebuffer.name(), depthAttachment, depth->name(), 0);
    framebuffer.checkComplete(what);
    return framebuffer;
}

void FrameTargets::ensure(const FramePlan& plan) {
    const int w = gbuffer_.width(), h = gbuffer_.height();
    // Every output framebuffer has the G-buffer's depth: the forward path tests and writes it, the
    // full-screen passes test it so that llvmpipe shades only covered pixels (LightingPass.cpp), the
    // light volumes test and stencil it.
    const gl::Texture* depth = &gbuffer_.depth;
    const GLenum depthAttachment = gbuffer_.hasStencil() ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    if (plan.hasTarget(TARGET_DISPLAY) && !display) {
        display = makeTarget(DISPLAY_FORMAT, w, h, bytes_);
        displayPass_ = colorTargets({&display}, depth, depthAttachment, "display target");
    }
    if (plan.hasTarget(TARGET_RADIANCE) && !radiance) {
        radiance = makeTarget(RADIANCE_FORMAT, w, h, bytes_);
        radiancePass_ = colorTargets({&radiance}, depth, depthAttachment, "radiance target");
    }
    if (plan.hasTarget(TARGET_AOV) && !aov) {
        aov = makeTarget(RADIANCE_FORMAT, w, h, bytes_);
        aovPass_ = colorTargets({&aov}, depth, depthAttachment, "AOV target");
    }
    if (plan.hasTarget(TARGET_POST_DISPLAY) && !postDisplay) {
        postDisplay = makeTarget(DISPLAY_FORMAT, w, h, bytes_);
        postEdges = makeTarget(POST_EDGES_FORMAT, w, h, bytes_);
        postDisplayPass_ =
            colorTargets({&postDisplay}, &postEdges, GL_DEPTH_ATTACHMENT, "post-processed display target");
        postLuma = makeTarget(POST_LUMA_FORMAT, w, h, bytes_);
        postLumaPass_ = colorTargets({&postLuma}, nullptr, GL_NONE, "FXAA luma target");
        // FXAA reads the display and luma images bilinearly, clamped to their edges (GL's defaults
        // would repeat them).
        for (const gl::Texture* texture : {&display, &postLuma}) {
            glTextureParameteri(texture->name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTextureParameteri(texture->name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTextureParameteri(texture->name(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTextureParameteri(texture->name(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
    }
    if (plan.hasTarget(TARGET_SAMPLE_SUM) && !sampleSum) {
        sampleSum = makeTarget(SAMPLE_SUM_FORMAT, w, h, bytes_);
        sampleSumPass_ = colorTargets({&sampleSum}, depth, depthAttachment, "sample sum target");
    }
    if (plan.keepRadiance && !displayKeepPass_)
        displayKeepPass_ =
            colorTargets({&display, &radiance}, depth, depthAttachment, "display and radiance target");
}

GLuint FrameTargets::displayFramebuffer(bool keepRadiance) const {
    return keepRadiance ? displayKeepPass_.name() : displayPass_.name();
}

} // namespace nacre::render
