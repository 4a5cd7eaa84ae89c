#pragma once
// A headless GL context shared by every test of a GL test binary, and the check that a test left no
// GL error or high-severity debug message behind.

#include "gl/Context.h"
#include "gl/DebugOutput.h"

#include <gtest/gtest.h>
#include <memory>

namespace nacre::test {

class GlContext {
  public:
    static GlContext& get(); // made on first use (EGL, then OSMesa)
    gl::DebugOutput& debug() { return *debug_; }
    gl::HeadlessContext& context() { return *context_; }

  private:
    GlContext();
    std::unique_ptr<gl::HeadlessContext> context_;
    std::unique_ptr<gl::DebugOutput> debug_;
};

// Fails the current test for every GL error reported since the last call.
void expectNoGlErrors();

// A test fixture for GL tests: a current context before, no GL error after.
class GlTest : public ::testing::Test {
  protected:
    void SetUp() override {
        GlContext::get();
        expectNoGlErrors();
    }
    void TearDown() override { expectNoGlErrors(); }
};

} // namespace nacre::test
