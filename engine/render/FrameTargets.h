#pragma once
// The frame's output targets, apart from the G-buffer: the 8-bit display image, the linear radiance,
// the AOV floats, each allocated the first time a plan names it
// (FramePlan::targets) and kept while the size and the G-buffer stay; and the framebuffers that
// combine them with the G-buffer's depth. Formats and why: GBuffer.h.

#include "gl/Objects.h"
#include "render/GBuffer.h"

#include <cstddef>

namespace nacre::render {

class FrameTargets {
  public:
    // Borrows the G-buffer's depth, which every framebuffer here has as its depth attachment.
    explicit FrameTargets(const GBuffer& gbuffer) : gbuffer_(gbuffer) {}

    // Allocates what `plan` names and this holds not yet.
    void ensure(const FramePlan& plan);

    std::size_t bytes() const { return bytes_; }

    // The lighting, resolve or forward pass's target: display, with the radiance at location 1 when
    // the plan keeps it (KEEP_RADIANCE).
    GLuint displayFramebuffer(bool keepRadiance) const;
    // The radiance alone: a radiance frame's, and the light volumes' (the depth is the G-buffer's
    // depth-stencil then).
    GLuint radianceFramebuffer() const { return radiancePass_.name(); }
    GLuint aovFramebuffer() const { return aovPass_.name(); }
    // The sample sum (FramePlan::sumsSamples), with the G-buffer's depth for the covered-pixels test.
    GLuint sampleSumFramebuffer() const { return sampleSumPass_.name(); }

    // The post-process anti-aliased display image (PostAa), with the edge mask as its depth; and
    // FXAA's luma image.
    GLuint postDisplayFramebuffer() const { return postDisplayPass_.name(); }
    GLuint postLumaFramebuffer() const { return postLumaPass_.name(); }

    gl::Texture display, radiance, aov, sampleSum, postDisplay, postLuma, postEdges;

  private:
    gl::Framebuffer colorTargets(std::initializer_list<const gl::Texture*> colors, const gl::Texture* depth,
                                 GLenum depthAttachment, const char* what);

    const GBuffer& gbuffer_;
    gl::Framebuffer displayPass_, displayKeepPass_, radiancePass_, aovPass_, sampleSumPass_, postDisplayPass_,
        postLumaPass_;
    std::size_t bytes_ = 0;
};

} // namespace nacre::render
