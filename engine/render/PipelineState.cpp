#include "render/PipelineState.h"

namespace nacre::render {
namespace {
void enable(GLenum capability, bool on) {
    if (on)
        glEnable(capability);
    else
        glDisable(capability);
}
} // namespace

void PipelineStateCache::apply(const PipelineState& s) {
    const PipelineState& c = current_;
    const bool all = !known_;
    auto changed = [&](auto PipelineState::*member) { return all || s.*member != c.*member; };
    if (changed(&PipelineState::depthTest)) enable(GL_DEPTH_TEST, s.depthTest);
    if (changed(&PipelineState::depthFunc)) glDepthFunc(s.depthFunc);
    if (changed(&PipelineState::depthWrite)) glDepthMask(s.depthWrite ? GL_TRUE : GL_FALSE);
    if (changed(&PipelineState::depthClamp)) enable(GL_DEPTH_CLAMP, s.depthClamp);
    if (changed(&PipelineState::colorWrite)) {
        const GLboolean on = s.colorWrite ? GL_TRUE : GL_FALSE;
        glColorMask(on, on, on, on);
    }
    if (changed(&PipelineState::blend)) enable(GL_BLEND, s.blend);
    if (changed(&PipelineState::blendSource) || changed(&PipelineState::blendDestination))
        glBlendFunc(s.blendSource, s.blendDestination);
    if (changed(&PipelineState::cull)) {
        enable(GL_CULL_FACE, s.cull != CullMode::None);
        if (s.cull != CullMode::None) glCullFace(s.cull == CullMode::Front ? GL_FRONT : GL_BACK);
    }
    if (changed(&PipelineState::frontFace)) glFrontFace(s.frontFace);
    if (changed(&PipelineState::stencilTest)) enable(GL_STENCIL_TEST, s.stencilTest);
    if (changed(&PipelineState::stencilFunc) || changed(&PipelineState::stencilReference) ||
        changed(&PipelineState::stencilMask))
        glStencilFunc(s.stencilFunc, s.stencilReference, s.stencilMask);
    if (changed(&PipelineState::stencilFront))
        glStencilOpSeparate(GL_FRONT, s.stencilFront.stencilFail, s.stencilFront.depthFail,
                            s.stencilFront.pass);
    if (changed(&PipelineState::stencilBack))
        glStencilOpSeparate(GL_BACK, s.stencilBack.stencilFail, s.stencilBack.depthFail, s.stencilBack.pass);
    if (changed(&PipelineState::framebufferSrgb)) enable(GL_FRAMEBUFFER_SRGB, s.framebufferSrgb);
    current_ = s;
    known_ = true;
}

} // namespace nacre::render
