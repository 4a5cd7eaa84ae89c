// Guards: a 4.5 core context exists headless; KHR_debug output catches GL errors (so that every other
// GL test's "no GL error" check can fail); RAII objects release their names.
#include "gl/GL.h"
#include "gl/Objects.h"
#include "support/GlContext.h"

#include <gtest/gtest.h>
#include <string>

namespace nacre::test {
namespace {

class ContextGLTest : public GlTest {};

TEST_F(ContextGLTest, IsOpenGl45Core) {
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_TRUE(major > 4 || (major == 4 && minor >= 5)) << major << "." << minor;
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_FALSE(GlContext::get().context().renderer().empty());
}

TEST_F(ContextGLTest, DebugOutputReportsAnError) {
    glBindTexture(0xDEAD, 0); // an invalid enum
    const auto errors = GlContext::get().debug().takeErrors();
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.front().find("error"), std::string::npos) << errors.front();
}

TEST_F(ContextGLTest, ObjectsAreDeletedWithTheirOwner) {
    GLuint name = 0;
    {
        gl::Buffer buffer = gl::Buffer::create(64, nullptr);
        name = buffer.name();
        EXPECT_TRUE(glIsBuffer(name));
        gl::Buffer moved = std::move(buffer);
        EXPECT_EQ(buffer.name(), 0u);
        EXPECT_EQ(moved.name(), name);
    }
    EXPECT_FALSE(glIsBuffer(name));
}

TEST(ContextBackends, ParseNames) {
    EXPECT_EQ(gl::parseBackend("egl"), gl::Backend::Egl);
    EXPECT_EQ(gl::parseBackend("osmesa"), gl::Backend::Osmesa);
    EXPECT_THROW(gl::parseBackend("vulkan"), std::invalid_argument);
}

} // namespace
} // namespace nacre::test
