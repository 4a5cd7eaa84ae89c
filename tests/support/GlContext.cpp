#include "support/GlContext.h"

namespace nacre::test {

GlContext::GlContext()
    : context_(gl::createHeadlessContext({gl::Backend::Auto, true})),
      debug_(std::make_unique<gl::DebugOutput>(false)) {}

GlContext& GlContext::get() {
    static GlContext instance;
    return instance;
}

void expectNoGlErrors() {
    for (const auto& error : GlContext::get().debug().takeErrors()) ADD_FAILURE() << error;
}

} // namespace nacre::test
