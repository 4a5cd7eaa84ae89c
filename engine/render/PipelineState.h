#pragma once
// GL render state as one value (bgfx's idea): a pass says the whole state it draws with, and the
// cache sets only what differs from what is set, instead of each pass enabling and restoring state by
// hand. The default value is the engine's resting state: nothing enabled, reversed-Z's GREATER, depth
// and color writes on.

#include "gl/GL.h"

namespace nacre::render {

enum class CullMode { None, Back, Front };

struct StencilOps {
    GLenum stencilFail = GL_KEEP, depthFail = GL_KEEP, pass = GL_KEEP;
    bool operator==(const StencilOps&) const = default;
};

struct PipelineState {
    bool depthTest = false;
    GLenum depthFunc = GL_GREATER; // reversed Z: nearer is greater (docs/numerics.md)
    bool depthWrite = true;
    bool depthClamp = false;
    bool colorWrite = true; // all four channels, or none
    bool blend = false;
    GLenum blendSource = GL_ONE, blendDestination = GL_ZERO;
    CullMode cull = CullMode::None;
    GLenum frontFace = GL_CCW;
    bool stencilTest = false;
    GLenum stencilFunc = GL_ALWAYS;
    GLint stencilReference = 0;
    GLuint stencilMask = 0xFF;
    StencilOps stencilFront, stencilBack;
    // Writes to sRGB-format targets are encoded by the store (GL_FRAMEBUFFER_SRGB).
    bool framebufferSrgb = false;

    bool operator==(const PipelineState&) const = default;
};

class PipelineStateCache {
  public:
    // Sets what differs from the state last applied (everything, after invalidate()).
    void apply(const PipelineState& state);
    // Code outside the cache (an overlay, a GUI, the environment's preprocessing) changed GL state.
    void invalidate() { known_ = false; }

  private:
    PipelineState current_;
    bool known_ = false;
};

} // namespace nacre::render
