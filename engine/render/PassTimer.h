#pragma once
// Each timed pass's GPU time (GL_TIME_ELAPSED, gl::GpuTimer) and CPU time, into FrameStats::passes in
// the order the passes ran.

#include "gl/GpuTimer.h"
#include "render/FrameStats.h"

#include <string>

namespace nacre::render {

class PassTimer {
  public:
    // Bind the pass's framebuffer first: llvmpipe loses the start time of a query begun before a
    // framebuffer change (it then reports the time since the context was made).
    void begin(const std::string& pass);
    void end(FrameStats& stats);
    // After the frame's glFinish: the GPU times into stats.passes.
    void collect(FrameStats& stats);
    // llvmpipe reports a meaningless duration (about the time since the context was made) for the first
    // GL_TIME_ELAPSED query around the first rendering of a context: spend it on a clear of this
    // framebuffer's depth, once, and drop its result.
    void warmUp(GLuint framebuffer);

  private:
    gl::GpuTimer timer_;
    std::string current_;
    double startMs_ = 0.0;
    bool warmedUp_ = false;
};

double nowMs(); // a steady clock, in milliseconds

} // namespace nacre::render
