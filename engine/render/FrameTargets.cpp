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
    const GLenum depthAttachment = gbuffer_.hasStencil() ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    const bool forward = plan.path == RenderPath::Forward;
    if (plan.hasTarget(TARGET_DISPLAY) && !display) {
        display = makeTarget(DISPLAY_FORMAT, w, h, bytes_);
        displayPass_ = colorTargets({&display}, nullptr, 0, "display target");
    }
    if (plan.hasTarget(TARGET_RADIANCE) && !radiance) {
        radiance = makeTarget(RADIANCE_FORMAT, w, h, bytes_);
        radiancePass_ = colorTargets({&radiance}, nullptr, 0, "radiance target");
    }
    if (plan.hasTarget(TARGET_AOV) && !aov) {
        aov = makeTarget(RADIANCE_FORMAT, w, h, bytes_);
        aovPass_ = colorTargets({&aov}, nullptr, 0, "AOV target");
    }
    if (plan.hasTarget(TARGET_DEPTH_COPY) && !depthCopy) {
        depthCopy = makeTarget(GL_R32F, w, h, bytes_);
        depthCopyPass_ = colorTargets({&depthCopy}, nullptr, 0, "depth copy target");
    }
    if (plan.keepRadiance && !forward && !displayKeepPass_)
        displayKeepPass_ = colorTargets({&display, &radiance}, nullptr, 0, "display and radiance target");
    if (forward && plan.output == Output::Display && !plan.keepRadiance && !forwardDisplayPass_)
        forwardDisplayPass_ =
            colorTargets({&display}, &gbuffer_.depth, depthAttachment, "forward display target");
    if (forward && plan.keepRadiance && !forwardDisplayKeepPass_)
        forwardDisplayKeepPass_ = colorTargets({&display, &radiance}, &gbuffer_.depth, depthAttachment,
                                               "forward display and radiance target");
    if (forward && plan.output == Output::Radiance && !forwardRadiancePass_)
        forwardRadiancePass_ =
            colorTargets({&radiance}, &gbuffer_.depth, depthAttachment, "forward radiance target");
    if (plan.lighting == LightingMode::Volumes && !volumePass_)
        volumePass_ =
            colorTargets({&radiance}, &gbuffer_.depth, GL_DEPTH_STENCIL_ATTACHMENT, "light volume target");
}

GLuint FrameTargets::displayFramebuffer(bool keepRadiance) const {
    return keepRadiance ? displayKeepPass_.name() : displayPass_.name();
}

GLuint FrameTargets::forwardFramebuffer(bool toDisplay, bool keepRadiance) const {
    if (!toDisplay) return forwardRadiancePass_.name();
    return keepRadiance ? forwardDisplayKeepPass_.name() : forwardDisplayPass_.name();
}

} // namespace nacre::render
