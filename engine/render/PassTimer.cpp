#include "render/PassTimer.h"

#include <chrono>

namespace nacre::render {

double nowMs() {
    using clock = std::chrono::steady_clock;
    return std::chrono::duration<double, std::milli>(clock::now().time_since_epoch()).count();
}

void PassTimer::begin(const std::string& pass) {
    current_ = pass;
    startMs_ = nowMs();
    timer_.begin(pass);
}

void PassTimer::end(FrameStats& stats) {
    timer_.end();
    stats.passes.push_back({current_, 0.0, nowMs() - startMs_});
}

void PassTimer::collect(FrameStats& stats) {
    const auto gpuTimes = timer_.collect();
    for (std::size_t i = 0; i < gpuTimes.size() && i < stats.passes.size(); ++i)
        stats.passes[i].gpuMs = gpuTimes[i].second;
}

void PassTimer::warmUp(GLuint framebuffer) {
    if (warmedUp_) return;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    timer_.begin("warm-up");
    const float farDepth = 0.0f;
    glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &farDepth);
    timer_.collect();
    warmedUp_ = true;
}

} // namespace nacre::render
