#pragma once
// The --json report: one JSON object describing the frames rendered.

#include "render/FrameStats.h"

#include <string>
#include <vector>

namespace nacre::app {

struct RunTimings {
    double loadMs = 0.0;
    double prepareMs = 0.0;
    double contextMs = 0.0;
    double uploadMs = 0.0;
};

struct ReportContext {
    std::string scene;
    std::string backend;   // "EGL surfaceless (Mesa)", ...
    std::string renderer;  // GL_RENDERER
    int width = 0, height = 0;
    std::size_t gbufferBytes = 0, textureBytes = 0, bufferBytes = 0;
};

// With one frame, timings are plain numbers; with several (--repeat), each timing is
// {"median", "min", "max"} over the measured frames.
std::string frameReportJson(const ReportContext& context, const RunTimings& timings,
                            const std::vector<render::FrameStats>& frames);

}  // namespace nacre::app
